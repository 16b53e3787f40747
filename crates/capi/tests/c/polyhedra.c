/* freeglut 3's other shapes, lit: tetrahedron, octahedron, dodecahedron, icosahedron,
 * rhombic dodecahedron, cylinder and Sierpinski sponge, solid (top row) and wire
 * (bottom row), under a local light with a specular highlight. Their normals are
 * freeglut's as they are (the icosahedron's and half the rhombic dodecahedron's are
 * not unit) and GL_NORMALIZE is off (GL_RESCALE_NORMAL undoes the uniform scale), so
 * lighting sees their lengths. */
#include <GL/freeglut.h>
#include "snapshot.h"

static void at(int column, int row, float angle)
{
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 12.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glTranslatef(-4.5f + 1.5f * column, row == 0 ? 0.8f : -0.8f, 0.0);
    glRotatef(angle, 1.0, 1.0, 0.0);
    glScalef(0.65f, 0.65f, 0.65f);
}

static void shapes(int wire)
{
    double offset[3] = {0.0, 0.0, 0.0};
    int row = wire ? 1 : 0;
    at(0, row, 20.0);
    wire ? glutWireTetrahedron() : glutSolidTetrahedron();
    at(1, row, 35.0);
    wire ? glutWireOctahedron() : glutSolidOctahedron();
    at(2, row, 50.0);
    glScalef(0.58f, 0.58f, 0.58f);
    wire ? glutWireDodecahedron() : glutSolidDodecahedron();
    at(3, row, 65.0);
    wire ? glutWireIcosahedron() : glutSolidIcosahedron();
    at(4, row, 80.0);
    wire ? glutWireRhombicDodecahedron() : glutSolidRhombicDodecahedron();
    at(5, row, -60.0);
    glTranslatef(0.0, 0.0, -0.7f);
    if (wire)
        glutWireCylinder(0.7, 1.4, 12, 3);
    else
        glutSolidCylinder(0.7, 1.4, 12, 3);
    at(6, row, 30.0);
    if (wire)
        glutWireSierpinskiSponge(3, offset, 1.0);
    else
        glutSolidSierpinskiSponge(3, offset, 1.0);
}

static void display(void)
{
    GLfloat pos[] = {2.0, 3.0, 4.0, 1.0};
    GLfloat colour[] = {0.2, 0.4, 0.65, 1.0};
    GLfloat white[] = {0.6, 0.6, 0.6, 1.0};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(20.0, 700.0 / 260.0, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, colour);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0);
    shapes(0);
    shapes(1);
    snapshot();
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    snapshot_init(argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(700, 260);
    glutCreateWindow("polyhedra");
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_RESCALE_NORMAL);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
