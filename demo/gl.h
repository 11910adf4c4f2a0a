/* gl.h - the GL declarations the shared drawing code uses: the core profile's prototypes
 * (Debian's glcorearb.h). The functions come from libGL (window) or libOSMesa (renderer),
 * which both export them; nothing is loaded by hand. */
#ifndef SW_DEMO_GL_H
#define SW_DEMO_GL_H
#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>
#endif
