# One-off migration (0.1.0): in C files, a function that takes a gfst_err * returns
# gfst_status, not int; continuation lines of its signature move with it.
# Usage: python3 scripts/sweep-status.py FILES  (then: make, and align by hand if needed)
import re, sys
def sweep(path):
    s = open(path).read()
    lines = s.split('\n')
    out = []
    i = 0
    n = 0
    while i < len(lines):
        L = lines[i]
        m = re.match(r'^((?:static )?(?:inline )?)int (\w+)\(', L)
        if m:
            # collect the signature up to the closing parenthesis
            j = i
            sig = L
            depth = L.count('(') - L.count(')')
            while depth > 0 and j + 1 < len(lines):
                j += 1
                sig += '\n' + lines[j]
                depth += lines[j].count('(') - lines[j].count(')')
            if 'gfst_err' in sig:
                n += 1
                out.append(L.replace(m.group(1) + 'int ', m.group(1) + 'gfst_status ', 1))
                for k in range(i + 1, j + 1):
                    c = lines[k]
                    out.append(' ' * 8 + c if c.startswith(' ') else c)
                i = j + 1
                continue
        out.append(L)
        i += 1
    if n:
        open(path, 'w').write('\n'.join(out))
    return n
tot = 0
for p in sys.argv[1:]:
    k = sweep(p)
    tot += k
    print(p, k)
print('total', tot)
