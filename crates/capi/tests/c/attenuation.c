/* The three attenuation cases side by side, 1 / (kc + kl d + kq d^2): constant
 * (kc = 2), linear (kl = 0.5), quadratic (kq = 0.25); a lamp 1.5 above a floor. */
#include <GL/glut.h>
#include "snapshot.h"

static void panel(int i, float kc, float kl, float kq)
{
    GLfloat pos[] = {0.0, 1.5, 0.0, 1.0};
    glViewport(i * 160, 0, 160, 160);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, 1.0, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 4.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, kc);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, kl);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, kq);
    glNormal3f(0.0, 1.0, 0.0);
    for (int r = -8; r < 8; r++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int c = -8; c <= 8; c++) {
            glVertex3f(c * 0.4f, 0.0, r * 0.4f);
            glVertex3f(c * 0.4f, 0.0, (r + 1) * 0.4f);
        }
        glEnd();
    }
    glPushMatrix();
    glTranslatef(0.0, 0.5, 0.0);
    glutSolidSphere(0.5, 24, 12);
    glPopMatrix();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    panel(0, 2.0, 0.0, 0.0);
    panel(1, 0.0, 0.5, 0.0);
    panel(2, 0.0, 0.0, 0.25);
    snapshot();
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    snapshot_init(argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(480, 160);
    glutCreateWindow("attenuation");
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.1, 0.1, 0.15, 1.0);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
