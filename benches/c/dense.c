/* benches/scenes/dense.toml as a C program draws it: a 512 x 256 sphere (radius 1.3) in
 * client arrays of floats, drawn each frame by one glDrawElements of its 262,144
 * triangles (unsigned int indices), Gouraud, one directional light. */
#include "bench.h"
#include "sphere.h"

static void draw(void)
{
    sphere_state();
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, positions);
    glNormalPointer(GL_FLOAT, 0, normals);
    glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, indices);
}
