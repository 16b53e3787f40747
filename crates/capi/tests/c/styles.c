/* GLU's draw styles: a sphere and a cylinder as lines, a cylinder, a disk and a partial
 * disk as silhouettes and lines, a sphere as points; lit, with flat and smooth normals. */
#include <GL/glut.h>
#include "snapshot.h"

static void at(float x, float y, float tilt)
{
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 9.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glTranslatef(x, y, 0.0);
    glRotatef(tilt, 1.0, 0.0, 0.0);
}

static void display(void)
{
    GLfloat pos[] = {1.0, 2.0, 3.0, 0.0};
    GLfloat colour[] = {0.3, 0.8, 0.9, 1.0};
    GLUquadric *q = gluNewQuadric();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.5, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, colour);

    gluQuadricDrawStyle(q, GLU_LINE);
    at(-3.0, 1.3, -70.0);
    gluSphere(q, 1.0, 14, 7);
    at(0.0, 0.6, -60.0);
    gluCylinder(q, 0.8, 0.4, 1.6, 12, 3);
    at(3.0, 1.3, -50.0);
    gluQuadricNormals(q, GLU_FLAT);
    gluDisk(q, 0.3, 1.0, 12, 3);

    gluQuadricDrawStyle(q, GLU_SILHOUETTE);
    gluQuadricNormals(q, GLU_SMOOTH);
    at(-3.0, -1.6, -60.0);
    gluCylinder(q, 0.7, 0.7, 1.2, 16, 4);
    at(0.0, -1.5, -40.0);
    gluPartialDisk(q, 0.2, 1.0, 16, 2, 45.0, 200.0);

    gluQuadricDrawStyle(q, GLU_POINT);
    at(3.0, -1.5, -80.0);
    gluSphere(q, 0.9, 16, 8);
    gluDeleteQuadric(q);
    snapshot();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    snapshot_init(argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(360, 240);
    glutCreateWindow("GLU draw styles");
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
