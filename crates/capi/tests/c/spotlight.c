/* A spotlight over a tiled floor and a sphere: cutoff 25 degrees, exponent 10. */
#include <GL/glut.h>
#include "snapshot.h"

static void floor_grid(int n, float size)
{
    float step = 2.0f * size / n;
    glNormal3f(0.0, 1.0, 0.0);
    glBegin(GL_QUADS);
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            float x = -size + i * step, z = -size + j * step;
            glVertex3f(x, 0.0, z);
            glVertex3f(x, 0.0, z + step);
            glVertex3f(x + step, 0.0, z + step);
            glVertex3f(x + step, 0.0, z);
        }
    glEnd();
}

static void display(void)
{
    GLfloat pos[] = {0.0, 4.0, 0.0, 1.0};
    GLfloat dir[] = {0.3, -1.0, 0.0};
    GLfloat white[] = {1.0, 1.0, 1.0, 1.0};
    GLfloat grey[] = {0.7, 0.7, 0.7, 1.0};
    GLfloat red[] = {0.9, 0.2, 0.1, 1.0};

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 5.0, 8.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 25.0);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 10.0);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, grey);
    floor_grid(40, 4.0);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0);
    glPushMatrix();
    glTranslatef(1.0, 0.8, 0.0);
    glutSolidSphere(0.8, 32, 16);
    glPopMatrix();
    snapshot();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / h, 1.0, 30.0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    snapshot_init(argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("spotlight");
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
