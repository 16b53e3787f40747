/* dense.c's sphere unrolled, as a program that keeps a triangle soup draws it: a
 * position and a normal per corner of each of its 262,144 triangles in float client
 * arrays (786,432 of each, every grid point repeated by each triangle using it), drawn
 * each frame by one glDrawArrays(GL_TRIANGLES). */
#include "bench.h"
#include "sphere.h"

static GLfloat *soup_positions, *soup_normals;

/* The soup, built from the indexed sphere at the first frame (a warm-up one). */
static void unroll(void)
{
    soup_positions = malloc(sizeof(GLfloat) * 3 * count);
    soup_normals = malloc(sizeof(GLfloat) * 3 * count);
    for (int i = 0; i < count; i++)
        for (int c = 0; c < 3; c++) {
            soup_positions[3 * i + c] = positions[3 * indices[i] + c];
            soup_normals[3 * i + c] = normals[3 * indices[i] + c];
        }
}

static void draw(void)
{
    if (!soup_positions)
        unroll();
    sphere_state();
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, soup_positions);
    glNormalPointer(GL_FLOAT, 0, soup_normals);
    glDrawArrays(GL_TRIANGLES, 0, count);
}
