/*
 * Exact decimal-to-double conversion with a strtod fallback.
 *
 * Why exact: the project promises that every value read equals strtod's result bit for bit.
 * A token is read into a mantissa m of at most 19 significant digits (m < 2^64) and a decimal
 * scale k, value = m x 10^k. Three ways, fastest first:
 * - Clinger's fast path: m <= 2^53 and |k| <= 22. Both m and 10^|k| are exact doubles, so one
 *   IEEE multiply or divide gives the correctly rounded value, which is what strtod returns.
 * - The wide path, |k| <= 27 (where 5^|k| < 2^64), with 128-bit integers: 10^k = 5^k 2^k, so
 *   m x 10^k is the integer m x 5^k (k >= 0), or the quotient of m 2^j / 5^-k with its
 *   remainder (k < 0), times a power of two; that integer is rounded to 53 bits by hand
 *   (to nearest, ties to even), then scaled by the power of two, which is exact.
 * - Anything else (more than 19 digits, larger exponents, no 128-bit integers) goes to strtod.
 * The CMU files need only the first two: <= 8 significant digits, scales down to -24.
 */
#include "io/bvh_number.h"

#include <float.h>
#include <locale.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

const double sw__pow10_exact[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                    1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

#if defined(__SIZEOF_INT128__)
#define SW_WIDE_PATH 1
__extension__ typedef unsigned __int128 wide_uint;

/* 5^0 .. 5^27: every one below 2^63. */
static const uint64_t pow5[28] = {1u,
                                  5u,
                                  25u,
                                  125u,
                                  625u,
                                  3125u,
                                  15625u,
                                  78125u,
                                  390625u,
                                  1953125u,
                                  9765625u,
                                  48828125u,
                                  244140625u,
                                  1220703125u,
                                  6103515625u,
                                  30517578125u,
                                  152587890625u,
                                  762939453125u,
                                  3814697265625u,
                                  19073486328125u,
                                  95367431640625u,
                                  476837158203125u,
                                  2384185791015625u,
                                  11920928955078125u,
                                  59604644775390625u,
                                  298023223876953125u,
                                  1490116119384765625u,
                                  7450580596923828125u};

static int bit_length64(uint64_t x) { return x ? 64 - __builtin_clzll(x) : 0; }

static int bit_length(wide_uint x) {
    uint64_t high = (uint64_t)(x >> 64);
    return high ? 64 + bit_length64(high) : bit_length64((uint64_t)x);
}

/* The double nearest to (q + f) x 2^e2, ties to even, where 0 <= f < 1 is what was cut off
 * below q's last bit and inexact says f > 0; q > 0. The caller keeps the result a normal
 * double, so the final scaling by a power of two is exact. */
static double round_to_double(wide_uint q, int inexact, int e2) {
    int bits = bit_length(q);
    uint64_t mantissa = (uint64_t)q; /* exact when bits <= 53 (inexact is then never set) */
    if (bits > 53) {
        int extra = bits - 53;
        mantissa = (uint64_t)(q >> extra);
        wide_uint rest = q & (((wide_uint)1 << extra) - 1), half = (wide_uint)1 << (extra - 1);
        if (rest > half || (rest == half && (inexact || (mantissa & 1)))) mantissa++;
        e2 += extra;
    }
    return ldexp((double)mantissa, e2); /* 2^53 after rounding up is still exact */
}

/* m x 10^scale for 1 <= m < 2^64 and |scale| <= 27, correctly rounded. */
static double wide_value(uint64_t m, int scale) {
    if (scale >= 0) return round_to_double((wide_uint)m * pow5[scale], 0, scale);
    /* m / 5^s with s = -scale: shifted left by j so that the quotient has >= 55 bits (53 and
     * a round bit and a guard), which m 2^j < 2^118 keeps inside 128 bits. */
    uint64_t d = pow5[-scale];
    int j = 55 + bit_length64(d) - bit_length64(m);
    if (j < 0) j = 0;
    wide_uint n = (wide_uint)m << j, q = n / d;
    return round_to_double(q, n - q * d != 0, scale - j);
}
#else
#define SW_WIDE_PATH 0
#endif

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
    if (SW__NUMBER_FAST_PATH && !dropped && mantissa <= ((uint64_t)1 << 53) && scale >= -22 && scale <= 22) {
        double v = (double)mantissa;
        v = scale < 0 ? v / sw__pow10_exact[-scale] : v * sw__pow10_exact[scale];
        *out = negative ? -v : v;
        return SW__NUMBER_OK;
    }
#if SW_WIDE_PATH
    if (!dropped && scale >= -27 && scale <= 27) {
        double v = wide_value(mantissa, scale);
        *out = negative ? -v : v;
        return SW__NUMBER_OK;
    }
#endif
    return slow_parse(begin, p, out);

bad:
    while (!sw__is_token_end((unsigned char)*p)) p++;
    *end = p;
    return SW__NUMBER_SYNTAX;
}
