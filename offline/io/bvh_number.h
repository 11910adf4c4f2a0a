/* Private: exact, locale-independent decimal number parsing for the BVH reader and writer. */
#ifndef SW_OFFLINE_BVH_NUMBER_H
#define SW_OFFLINE_BVH_NUMBER_H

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

#endif
