/* Private: exact, locale-independent decimal number parsing for the BVH reader and writer. */
#ifndef SW_OFFLINE_BVH_NUMBER_H
#define SW_OFFLINE_BVH_NUMBER_H

#include <float.h>
#include <stdint.h>
#include <string.h>

/* What sw__number_parse found. */
typedef enum sw__number_status {
    SW__NUMBER_OK = 0,
    SW__NUMBER_SYNTAX, /* not a decimal number (also hex floats, "inf", "nan", "1.2.3") */
    SW__NUMBER_NOT_FINITE, /* a well-formed number that overflows to infinity */
    SW__NUMBER_OUT_OF_MEMORY /* a well-formed number too long for the stack buffer, and the
                                heap copy it needs could not be allocated */
} sw__number_status;

/* True for the bytes that end a token: space, \t \n \v \f \r and NUL. */
static inline int sw__is_token_end(unsigned char c) {
    return c == ' ' || (c >= '\t' && c <= '\r') || c == '\0';
}

/*
 * Parses the decimal number that starts at p and runs to the next white space or NUL byte
 * (the text must be NUL-terminated somewhere after p). Grammar:
 * [+-] (digits [. [digits]] | . digits) [(e|E) [+-] digits]; the whole token must match.
 * On SW__NUMBER_OK *out holds exactly what strtod gives for the same text in the C locale
 * (bit for bit, signed zeros included), whatever the current locale. *end always receives
 * the end of the token (first white space or NUL), also on failure.
 * Thread-safe; allocates only for tokens of 512 bytes or more that take the strtod path
 * (a copy of the token, freed before returning), and reports SW__NUMBER_OUT_OF_MEMORY when
 * that allocation fails.
 */
sw__number_status sw__number_parse(const char *p, const char **end, double *out);

/* The exact fast path needs double arithmetic done in binary64 (SSE2, AArch64...). With x87
 * excess precision (FLT_EVAL_METHOD != 0) it could round twice, so it is switched off. */
#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD == 0
#define SW__NUMBER_FAST_PATH 1
#else
#define SW__NUMBER_FAST_PATH 0
#endif

/* 10^0 .. 10^22, every one an exact double. */
extern const double sw__pow10_exact[23];

/* Readable bytes sw__number_parse_inline needs after a text's terminating NUL (it loads the
 * fraction's digits 8 bytes at a time). */
#define SW__NUMBER_PADDING 8

#if SW__NUMBER_FAST_PATH && defined(__GNUC__) && defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
#define SW__NUMBER_INLINE 1
/* How many of the 8 bytes at s are leading decimal digits (0..8), and their value in *value.
 * One 8-byte load (SWAR): a byte is a digit when (byte ^ '0') < 10; the first one that is not
 * sets the lowest 0x80 bit of `stop`. The digits before it, moved to the top of the word (the
 * first, most significant, digit is in the lowest byte), are summed in pairs, fours and eights
 * by three multiplies (the trick simdjson and fast_float use). */
static inline unsigned sw__leading_digits(const unsigned char *s, uint64_t *value) {
    uint64_t w;
    memcpy(&w, s, 8);
    uint64_t a = w ^ 0x3030303030303030u;
    uint64_t stop = (((a & 0x7f7f7f7f7f7f7f7fu) + 0x7676767676767676u) | a) & 0x8080808080808080u;
    unsigned n = stop ? (unsigned)__builtin_ctzll(stop) >> 3 : 8;
    uint64_t v = stop ? (a << 8) << (56 - 8 * n) : a; /* n = 0 shifts all out */
    v = v * 10 + (v >> 8);
    v = (((v & 0x000000ff000000ffu) * 0x000f424000000064u) + (((v >> 16) & 0x000000ff000000ffu) * 0x0000271000000001u)) >> 32;
    *value = (uint32_t)v;
    return n;
}
#else
#define SW__NUMBER_INLINE 0
#endif

/*
 * sw__number_parse with its commonest case inline, for the frame lines: [+-] digits
 * [. digits] [(e|E) [+-] 1 or 2 digits], at most 15 digits in all (so m < 2^53), value
 * m x 10^k with |k| <= 22. Both m and 10^|k| are then exact doubles, so one IEEE multiply or
 * divide gives the correctly rounded value of the decimal, which is strtod's (Clinger's fast
 * path); a zero mantissa gives a zero of the token's sign, as strtod does. Every other token,
 * malformed ones included, goes to sw__number_parse; the contract is that function's, result
 * for result. The text must be followed by SW__NUMBER_PADDING readable bytes after its NUL.
 *
 * Written for few instructions per number (the frame lines are millions of numbers): the
 * integer part, usually one or two digits, byte by byte; the fraction (4 to 6 digits in the
 * CMU files, 7 to 12 in the generator's) 8 digits per load (sw__leading_digits).
 */
static inline sw__number_status sw__number_parse_inline(const char *p, const char **end, double *out) {
#if SW__NUMBER_INLINE
    static const uint64_t pow10_int[9] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000};
    const unsigned char *s = (const unsigned char *)p;
    unsigned negative = *s == '-';
    s += negative | (*s == '+');
    const unsigned char *first = s;
    uint64_t m = 0, part;
    for (unsigned d; (d = (unsigned)*s - '0') < 10u; s++) m = m * 10 + d;
    unsigned digits = (unsigned)(s - first);
    int scale = 0;
    if (*s == '.') {
        unsigned n = sw__leading_digits(++s, &part);
        m = m * pow10_int[n] + part;
        s += n;
        if (n == 8) { /* a second load; 16 or more fraction digits go below */
            unsigned more = sw__leading_digits(s, &part);
            if (more == 8) return sw__number_parse(p, end, out);
            m = m * pow10_int[more] + part;
            s += more;
            n += more;
        }
        digits += n;
        scale = -(int)n;
    }
    if ((*s | 0x20) == 'e') {
        const unsigned char *e = s + 1;
        unsigned exp_negative = *e == '-';
        e += exp_negative | (*e == '+');
        unsigned d0 = (unsigned)e[0] - '0', d1 = (unsigned)e[1] - '0';
        if (d0 > 9) return sw__number_parse(p, end, out);
        int exponent = (int)d0;
        e++;
        if (d1 <= 9) {
            exponent = exponent * 10 + (int)d1;
            e++;
        }
        scale += exp_negative ? -exponent : exponent;
        s = e; /* a third exponent digit fails the token-end test below */
    }
    if (digits - 1 >= 15u || (unsigned)(scale + 22) > 44u || !sw__is_token_end(*s)) return sw__number_parse(p, end, out);
    double v = scale < 0 ? (double)m / sw__pow10_exact[-scale] : (double)m * sw__pow10_exact[scale];
    *out = negative ? -v : v;
    *end = (const char *)s;
    return SW__NUMBER_OK;
#else
    return sw__number_parse(p, end, out);
#endif
}

#endif
