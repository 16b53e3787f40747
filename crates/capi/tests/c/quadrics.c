/* GLU's quadrics: a sphere, a cylinder capped by disks, a partial disk, with smooth
 * and flat normals, outside and inside. */
#include <GL/glut.h>
#include "snapshot.h"

static void display(void)
{
    GLfloat pos[] = {2.0, 3.0, 5.0, 0.0};
    GLfloat spec[] = {0.8, 0.8, 0.8, 1.0};
    GLfloat tan_[] = {0.8, 0.6, 0.4, 1.0};
    GLfloat teal[] = {0.2, 0.6, 0.7, 1.0};
    GLUquadric *q = gluNewQuadric();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.5, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 2.0, 9.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, tan_);

    glPushMatrix();
    glTranslatef(-2.5, 0.8, 0.0);
    gluSphere(q, 1.0, 24, 12);
    glPopMatrix();

    gluQuadricNormals(q, GLU_FLAT);
    glPushMatrix();
    glTranslatef(-2.5, -1.6, 0.0);
    gluSphere(q, 0.8, 10, 6);
    glPopMatrix();
    gluQuadricNormals(q, GLU_SMOOTH);

    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, teal);
    glPushMatrix();
    glTranslatef(0.0, -1.0, 0.0);
    glRotatef(-90.0, 1.0, 0.0, 0.0);
    gluCylinder(q, 1.0, 0.5, 2.0, 20, 3);
    glTranslatef(0.0, 0.0, 2.0);
    gluDisk(q, 0.0, 0.5, 20, 2);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(2.5, 0.0, 0.0);
    glRotatef(-60.0, 1.0, 0.0, 0.0);
    gluPartialDisk(q, 0.4, 1.2, 24, 3, 30.0, 250.0);
    gluQuadricOrientation(q, GLU_INSIDE);
    glTranslatef(0.0, 0.0, -0.8);
    gluCylinder(q, 0.6, 0.6, 0.6, 16, 1);
    glPopMatrix();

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
    glutCreateWindow("quadrics");
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
