/* The state freeglut's shapes leave: each solid and wire shape drawn after the
 * program enabled its own vertex, normal and (for some) colour arrays, then the arrays
 * still enabled, glGetError and the current normal and colour printed. */
#include <stdio.h>
#include <GL/freeglut.h>

static GLfloat positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
static GLfloat normals[9] = {0, 0, 1, 0, 0, 1, 0, 0, 1};
static GLfloat colors[4 * 20000];

static void show(const char *name, int with_colors)
{
    GLfloat n[3], c[4];
    GLenum error = glGetError();
    glGetFloatv(GL_CURRENT_NORMAL, n);
    glGetFloatv(GL_CURRENT_COLOR, c);
    printf("%s%s: arrays %d %d %d, error 0x%04X, normal %.3f %.3f %.3f, colour %.3f %.3f %.3f\n",
           name, with_colors ? " (colour array)" : "", glIsEnabled(GL_VERTEX_ARRAY),
           glIsEnabled(GL_NORMAL_ARRAY), glIsEnabled(GL_COLOR_ARRAY), error, n[0], n[1], n[2],
           c[0], c[1], c[2]);
}

static void own_arrays(int with_colors)
{
    glVertexPointer(3, GL_FLOAT, 0, positions);
    glNormalPointer(GL_FLOAT, 0, normals);
    glColorPointer(4, GL_FLOAT, 0, colors);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    if (with_colors)
        glEnableClientState(GL_COLOR_ARRAY);
    else
        glDisableClientState(GL_COLOR_ARRAY);
    glNormal3f(0.0f, 0.6f, 0.8f);
    glColor3f(0.9f, 0.5f, 0.2f);
}

#define SHAPE(call)                  \
    for (k = 0; k < 2; k++) {        \
        own_arrays(k);               \
        call;                        \
        show(#call, k);              \
    }

int main(int argc, char **argv)
{
    double offset[3] = {0, 0, 0};
    int i, k;
    for (i = 0; i < 4 * 20000; i++)
        colors[i] = (i % 4 == 2) ? 0.9f : 0.4f;
    glutInit(&argc, argv);
    glutInitWindowSize(32, 32);
    glutCreateWindow("glutstate");
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-2, 2, -2, 2, -2, 2);
    glMatrixMode(GL_MODELVIEW);

    SHAPE(glutSolidTeapot(0.5));
    SHAPE(glutSolidSphere(0.5, 8, 4));
    SHAPE(glutSolidSphere(0.5, 0, 0));
    SHAPE(glutSolidTorus(0.2, 0.5, 6, 8));
    SHAPE(glutSolidCube(0.5));
    SHAPE(glutSolidCone(0.5, 1.0, 8, 2));
    SHAPE(glutSolidCylinder(0.5, 1.0, 8, 2));
    SHAPE(glutSolidTetrahedron());
    SHAPE(glutSolidOctahedron());
    SHAPE(glutSolidDodecahedron());
    SHAPE(glutSolidIcosahedron());
    SHAPE(glutSolidRhombicDodecahedron());
    SHAPE(glutSolidSierpinskiSponge(1, offset, 0.5));
    SHAPE(glutWireTeapot(0.5));
    SHAPE(glutWireSphere(0.5, 8, 4));
    SHAPE(glutWireTorus(0.2, 0.5, 6, 8));
    SHAPE(glutWireCube(0.5));
    SHAPE(glutWireCone(0.5, 1.0, 8, 2));
    SHAPE(glutWireCylinder(0.5, 1.0, 8, 2));
    SHAPE(glutWireTetrahedron());
    SHAPE(glutWireOctahedron());
    SHAPE(glutWireDodecahedron());
    SHAPE(glutWireIcosahedron());
    SHAPE(glutWireRhombicDodecahedron());
    SHAPE(glutWireSierpinskiSponge(1, offset, 0.5));
    /* Between glBegin and glEnd every call of the shape is an error. */
    own_arrays(0);
    glBegin(GL_TRIANGLES);
    glutSolidSphere(0.5, 8, 4);
    glEnd();
    show("glutSolidSphere in glBegin", 0);
    return 0;
}
