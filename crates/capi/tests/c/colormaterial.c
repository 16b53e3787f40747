/* Colour material: glColor4f sets the ambient and diffuse of each object; the last
 * sphere is half transparent, blended over the others. */
#include <GL/glut.h>
#include "snapshot.h"

static void display(void)
{
    GLfloat pos[] = {-2.0, 3.0, 4.0, 0.0};
    GLfloat white[] = {1.0, 1.0, 1.0, 1.0};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.45, 0.45, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0, 0.0, -6.0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0);

    glColor4f(0.9, 0.1, 0.1, 1.0);
    glPushMatrix();
    glTranslatef(-1.4, 0.4, 0.0);
    glutSolidSphere(0.7, 30, 15);
    glPopMatrix();
    glColor4f(0.1, 0.8, 0.2, 1.0);
    glPushMatrix();
    glTranslatef(0.0, -0.4, -0.5);
    glRotatef(30.0, 1.0, 1.0, 0.0);
    glutSolidCube(1.1);
    glPopMatrix();
    glColor4f(0.2, 0.3, 1.0, 1.0);
    glPushMatrix();
    glTranslatef(1.4, 0.3, 0.0);
    glRotatef(60.0, 1.0, 0.0, 0.0);
    glutSolidTorus(0.25, 0.6, 16, 32);
    glPopMatrix();

    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    glColor4f(1.0, 0.9, 0.2, 0.5);
    glPushMatrix();
    glTranslatef(-0.5, 0.2, 1.5);
    glutSolidSphere(0.6, 30, 15);
    glPopMatrix();
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    snapshot();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    snapshot_init(argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("colour material");
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.05, 0.05, 0.05, 1.0);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
