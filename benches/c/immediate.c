/* dense.c in immediate mode, as a lecture's loop draws a mesh: the same sphere, each
 * frame between one glBegin(GL_TRIANGLES) and glEnd, a glNormal3fv and a glVertex3fv per
 * vertex of its 262,144 triangles (1.6 million calls a frame). */
#include "bench.h"
#include "sphere.h"

static void draw(void)
{
    sphere_state();
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < count; i++) {
        glNormal3fv(normals + 3 * indices[i]);
        glVertex3fv(positions + 3 * indices[i]);
    }
    glEnd();
}
