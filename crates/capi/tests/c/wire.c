/* freeglut's wire shapes, lit: sphere, cone, torus, cube and teapot. */
#include <GL/glut.h>
#include "snapshot.h"

static void at(float x, float y, float angle)
{
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 8.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glTranslatef(x, y, 0.0);
    glRotatef(angle, 1.0, 1.0, 0.0);
}

static void display(void)
{
    GLfloat pos[] = {1.0, 2.0, 3.0, 0.0};
    GLfloat colour[] = {0.9, 0.8, 0.3, 1.0};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 5.0 / 3.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, colour);
    at(-3.0, 1.2, 20.0);
    glutWireSphere(1.0, 16, 8);
    at(0.0, 1.2, -60.0);
    glutWireCone(0.8, 1.6, 12, 3);
    at(3.0, 1.2, 40.0);
    glutWireTorus(0.3, 0.8, 8, 16);
    at(-1.8, -1.4, 30.0);
    glutWireCube(1.4);
    at(1.8, -1.4, 10.0);
    glutWireTeapot(0.9);
    snapshot();
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    snapshot_init(argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 240);
    glutCreateWindow("wire shapes");
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
