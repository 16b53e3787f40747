/* A colour array left enabled while GLUT draws its shapes: freeglut sets its own vertex
 * and normal arrays and leaves GL_COLOR_ARRAY alone, so under GL_COLOR_MATERIAL the
 * program's colours (one per vertex of the shape's arrays) colour each solid and wire
 * shape, element i the shape's vertex i. */
#include <GL/glut.h>
#include "snapshot.h"

#define COLORS 4096
static GLfloat colors[COLORS][4];

static void display(void)
{
    GLfloat pos[] = {-2.0, 3.0, 4.0, 0.0};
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
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_FLOAT, 0, colors);

    glPushMatrix();
    glTranslatef(-1.4, 0.6, 0.0);
    glutSolidSphere(0.7, 24, 12);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.2, 0.7, -0.5);
    glRotatef(30.0, 1.0, 1.0, 0.0);
    glutSolidCube(0.9);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.5, 0.6, 0.0);
    glRotatef(60.0, 1.0, 0.0, 0.0);
    glutSolidTorus(0.2, 0.5, 12, 24);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(-1.3, -0.9, 0.0);
    glutSolidTeapot(0.5);
    glPopMatrix();

    glDisable(GL_LIGHTING);
    glPushMatrix();
    glTranslatef(0.2, -0.9, 0.0);
    glutWireSphere(0.6, 12, 8);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.5, -0.9, 0.0);
    glRotatef(20.0, 1.0, 1.0, 0.0);
    glutWireCube(0.8);
    glPopMatrix();
    glEnable(GL_LIGHTING);
    glDisableClientState(GL_COLOR_ARRAY);
    snapshot();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    int i;
    for (i = 0; i < COLORS; i++) {
        colors[i][0] = (float)(i % 7) / 6.0f;
        colors[i][1] = (float)((i / 7) % 5) / 4.0f;
        colors[i][2] = (float)((i / 35) % 3) / 2.0f;
        colors[i][3] = 1.0f;
    }
    glutInit(&argc, argv);
    snapshot_init(argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("colour array");
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.05, 0.05, 0.05, 1.0);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
