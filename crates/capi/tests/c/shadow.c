/* Planar projected shadows through the shadow matrix S = (P.L) I - L P^T: the floor
 * marks the stencil, the teapot is drawn flattened onto it, unlit, black at half alpha,
 * once per pixel (the stencil is zeroed where a shadow was blended). */
#include <GL/glut.h>
#include "snapshot.h"

static GLfloat light[4] = {2.0, 5.0, 1.5, 1.0};
static GLfloat plane[4] = {0.0, 1.0, 0.0, 0.0};

static void shadow_matrix(GLfloat m[16], const GLfloat p[4], const GLfloat l[4])
{
    GLfloat dot = p[0] * l[0] + p[1] * l[1] + p[2] * l[2] + p[3] * l[3];
    for (int col = 0; col < 4; col++)
        for (int row = 0; row < 4; row++)
            m[col * 4 + row] = (row == col ? dot : 0.0f) - l[row] * p[col];
}

static void floor_quad(void)
{
    glNormal3f(0.0, 1.0, 0.0);
    glBegin(GL_QUADS);
    glVertex3f(-4.0, 0.0, -4.0);
    glVertex3f(-4.0, 0.0, 4.0);
    glVertex3f(4.0, 0.0, 4.0);
    glVertex3f(4.0, 0.0, -4.0);
    glEnd();
}

static void teapot(void)
{
    glPushMatrix();
    glTranslatef(0.0, 0.9, 0.0);
    glRotatef(20.0, 0.0, 1.0, 0.0);
    glutSolidTeapot(0.9);
    glPopMatrix();
}

static void display(void)
{
    GLfloat floor_colour[] = {0.6, 0.7, 0.6, 1.0};
    GLfloat pot_colour[] = {0.8, 0.3, 0.2, 1.0};
    GLfloat m[16];
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 4.0 / 3.0, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 4.0, 8.0, 0.0, 0.5, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);

    /* The floor, marking the stencil with 1. */
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, floor_colour);
    floor_quad();

    /* The shadow: only on the floor, once per pixel. */
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(0.0, 0.0, 0.0, 0.5);
    shadow_matrix(m, plane, light);
    glPushMatrix();
    glMultMatrixf(m);
    teapot();
    glPopMatrix();
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glDisable(GL_STENCIL_TEST);

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, pot_colour);
    teapot();
    snapshot();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    snapshot_init(argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH | GLUT_STENCIL);
    glutInitWindowSize(320, 240);
    glutCreateWindow("planar shadow");
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glClearColor(0.2, 0.25, 0.35, 1.0);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
