/* Prints the OpenBLAS kernel set in use (OPENBLAS_CORETYPE or the detected CPU), for the
 * test logs: scripts/check.sh runs the tests under two core types. */
#include <stdio.h>

char *openblas_get_corename(void);   /* OpenBLAS extension (its cblas.h) */

int main(void)
{
    printf("%s\n", openblas_get_corename());
    return 0;
}
