// The public headers from C++ (g++ -std=c++11 -pedantic -Werror): gfst_complex is
// std::complex<double> there, and a C call through it gives what the same partial
// fraction computed in C++ gives.  TAP output, like the cmocka tests.
#include <gfst/gfst.h>

#include <cmath>
#include <cstdio>
#include <string>

static int ntest = 0, nfail = 0;

static void check(bool ok, const char *what)
{
    ntest++;
    if (!ok)
        nfail++;
    std::printf("%s %d - %s\n", ok ? "ok" : "not ok", ntest, what);
}

int main()
{
    // H(s) = D + r / (s - p) at s = 2 pi i f (gfst_ctrl_tf_eval, ctrl.h)
    const gfst_complex p(-3.0, 40.0), r(2.0, -1.5);
    const double D = 0.25, f[3] = {1.0, 6.5, 20.0};
    gfst_complex H[3];
    gfst_err err;
    gfst_err_clear(&err);
    gfst_status rc = gfst_ctrl_tf_eval(1, 1, 1, &p, &r, &D, 3, f, H, &err);
    check(rc == GFST_OK, "gfst_ctrl_tf_eval returns GFST_OK from C++");
    double maxerr = 0.0;
    for (int j = 0; j < 3; j++) {
        const gfst_complex s(0.0, 2.0 * M_PI * f[j]);
        maxerr = std::fmax(maxerr, std::abs(H[j] - (D + r / (s - p))));
    }
    check(maxerr < 1e-14, "std::complex<double> results agree with C++ arithmetic");
    rc = gfst_ctrl_tf_eval(1, 1, 1, &p, &r, &D, 3, f, NULL, &err);
    check(rc == GFST_EARG && std::string(err.arg) == "H", "a NULL output is GFST_EARG naming H");
    std::printf("1..%d\n", ntest);
    return nfail != 0;
}
