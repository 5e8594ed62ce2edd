/* The block-engine fuzz target (tests/fuzz/fuzz_blocks.c) replayed without libFuzzer:
 * its corpus, and inputs of a fixed pseudo-random sequence, each a script of diagram
 * edits that must end in OK or a status with a message, never a crash. */
#include <dirent.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "../fuzz/fuzz_blocks.c"

static int replay_dir(const char *dir)
{
    DIR *dp = opendir(dir);
    if (!dp)
        return -1;
    int n = 0;
    struct dirent *de;
    uint8_t buf[1 << 14];
    char path[512];
    while ((de = readdir(dp))) {
        if (de->d_name[0] == '.')
            continue;
        snprintf(path, sizeof path, "%s/%s", dir, de->d_name);
        FILE *f = fopen(path, "rb");
        if (!f)
            continue;
        size_t len = fread(buf, 1, sizeof buf, f);
        fclose(f);
        LLVMFuzzerTestOneInput(buf, len);
        n++;
    }
    closedir(dp);
    return n;
}

static void test_corpus(void **state)
{
    (void)state;
    assert_true(replay_dir("tests/fuzz/corpus_blocks") > 0);
}

/* 3000 scripts of 1-200 bytes from a 64-bit LCG (Knuth's MMIX constants). */
static void test_random_scripts(void **state)
{
    (void)state;
    uint64_t s = 20261223u;
    uint8_t buf[200];
    for (int k = 0; k < 3000; k++) {
        s = s * 6364136223846793005ULL + 1442695040888963407ULL;
        size_t len = 1 + (size_t)(s >> 33) % sizeof buf;
        for (size_t i = 0; i < len; i++) {
            s = s * 6364136223846793005ULL + 1442695040888963407ULL;
            buf[i] = (uint8_t)(s >> 56);
        }
        LLVMFuzzerTestOneInput(buf, len);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_corpus),
        cmocka_unit_test(test_random_scripts),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
