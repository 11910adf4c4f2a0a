/*
 * Fast exact decimal-to-double conversion (Clinger's fast path) with a strtod fallback.
 *
 * Why exact: the project promises that every value read equals strtod's result bit for bit.
 * A mantissa m <= 2^53 and a power of ten 10^k with k <= 22 are both exact doubles, so one
 * IEEE multiply or divide gives the correctly rounded value of m * 10^(+-k), which is what
 * strtod returns. That covers every number of the CMU files (<= 8 significant digits,
 * exponents down to e-17 after scaling); anything else goes to strtod.
 */
#include "io/bvh_number.h"

#include <float.h>
#include <locale.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* The fast path needs double arithmetic done in binary64 (SSE2, AArch64...). With x87
 * excess precision (FLT_EVAL_METHOD != 0) it could round twice, so it is switched off. */
#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD == 0
#define SW_FAST_PATH 1
#else
#define SW_FAST_PATH 0
#endif

static const double pow10_exact[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                       1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

static int is_digit(unsigned char c) { return c >= '0' && c <= '9'; }

/* strtod on a NUL-terminated copy of [begin, stop). The text is already validated as plain
 * decimal; '.' is swapped for the locale's decimal point so that the result is the C
 * locale's in any locale (strtod honours LC_NUMERIC). */
static sw__number_status slow_parse(const char *begin, const char *stop, double *out) {
    char local[512];
    size_t n = (size_t)(stop - begin);
    char *buf = n < sizeof local ? local : malloc(n + 1);
    if (!buf) return SW__NUMBER_OUT_OF_MEMORY;
    memcpy(buf, begin, n);
    buf[n] = '\0';
    const char *dp = localeconv()->decimal_point;
    if (dp && dp[0] && dp[0] != '.' && dp[1] == '\0') {
        char *dot = strchr(buf, '.');
        if (dot) *dot = dp[0];
    }
    char *endp = NULL;
    double v = strtod(buf, &endp);
    int consumed = endp == buf + n;
    if (buf != local) free(buf);
    if (!consumed) return SW__NUMBER_SYNTAX;
    if (!isfinite(v)) return SW__NUMBER_NOT_FINITE;
    *out = v;
    return SW__NUMBER_OK;
}

sw__number_status sw__number_parse(const char *p, const char **end, double *out) {
    const char *begin = p;
    int negative = 0;
    if (*p == '+' || *p == '-') negative = *p++ == '-';

    uint64_t mantissa = 0;
    int digits = 0;   /* significant digits taken into the mantissa (leading zeros are not) */
    int dropped = 0;  /* 1: a nonzero digit past the 19th was left out (fast path off) */
    int scale = 0;    /* value = mantissa * 10^scale, before the exponent part */
    int any = 0;      /* saw at least one digit before the exponent */
    while (is_digit((unsigned char)*p)) {
        any = 1;
        if (digits < 19) {
            if (mantissa || *p != '0') {
                mantissa = mantissa * 10 + (uint64_t)(*p - '0');
                digits++;
            }
        } else {
            dropped |= *p != '0'; /* a trailing zero is exact: scale carries it */
            scale++;
        }
        p++;
    }
    if (*p == '.') {
        p++;
        while (is_digit((unsigned char)*p)) {
            any = 1;
            if (digits < 19) {
                if (mantissa || *p != '0') {
                    mantissa = mantissa * 10 + (uint64_t)(*p - '0');
                    digits++;
                }
                scale--;
            } else if (*p != '0') {
                dropped = 1;
            }
            p++;
        }
    }
    if (!any) goto bad;
    if (*p == 'e' || *p == 'E') {
        p++;
        int exp_negative = 0;
        if (*p == '+' || *p == '-') exp_negative = *p++ == '-';
        if (!is_digit((unsigned char)*p)) goto bad;
        int exponent = 0;
        while (is_digit((unsigned char)*p)) {
            if (exponent < 100000) exponent = exponent * 10 + (*p - '0'); /* saturate: >> any double */
            p++;
        }
        scale += exp_negative ? -exponent : exponent;
    }
    if (!sw__is_token_end((unsigned char)*p)) goto bad;
    *end = p;

    if (mantissa == 0 && !dropped) { /* all digits zero: a signed zero whatever the exponent */
        *out = negative ? -0.0 : 0.0;
        return SW__NUMBER_OK;
    }
    if (SW_FAST_PATH && !dropped && mantissa <= ((uint64_t)1 << 53) && scale >= -22 && scale <= 22) {
        double v = (double)mantissa;
        v = scale < 0 ? v / pow10_exact[-scale] : v * pow10_exact[scale];
        *out = negative ? -v : v;
        return SW__NUMBER_OK;
    }
    return slow_parse(begin, p, out);

bad:
    while (!sw__is_token_end((unsigned char)*p)) p++;
    *end = p;
    return SW__NUMBER_SYNTAX;
}
