/* GL_LIGHT1 alone: its diffuse and specular default to black (only GL_LIGHT0's are
 * white), so with only its specular set the spheres show the ambient and a highlight;
 * the right one also gets a diffuse. */
#include <GL/glut.h>
#include "snapshot.h"

static void display(void)
{
    GLfloat pos[] = {-1.0, 2.0, 3.0, 1.0};
    GLfloat white[] = {1.0, 1.0, 1.0, 1.0};
    GLfloat diffuse[] = {0.7, 0.7, 0.9, 1.0};
    GLfloat black[] = {0.0, 0.0, 0.0, 1.0};
    GLfloat purple[] = {0.6, 0.2, 0.8, 1.0};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.4, 2.4, -1.2, 1.2, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT1, GL_POSITION, pos);
    glLightfv(GL_LIGHT1, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, purple);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 25.0);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, black);
    glPushMatrix();
    glTranslatef(-1.2, 0.0, 0.0);
    glutSolidSphere(1.0, 40, 20);
    glPopMatrix();
    glLightfv(GL_LIGHT1, GL_DIFFUSE, diffuse);
    glPushMatrix();
    glTranslatef(1.2, 0.0, 0.0);
    glutSolidSphere(1.0, 40, 20);
    glPopMatrix();
    snapshot();
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    snapshot_init(argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 200);
    glutCreateWindow("GL_LIGHT1");
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT1);
    glEnable(GL_DEPTH_TEST);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
