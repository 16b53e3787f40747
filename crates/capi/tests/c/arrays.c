/* Client arrays as C programs use them: doubles with a stride, unsigned-byte colours,
 * byte normals, glDrawArrays, glDrawElements with unsigned-short and unsigned-byte
 * indices, and glArrayElement between glBegin and glEnd. */
#include <GL/glut.h>
#include "snapshot.h"

/* x, y, z, then padding: a stride of 4 doubles. */
static const GLdouble strip[] = {
    -1.0, -0.6, 0.0, 9.0,  -1.0, 0.6, 0.0, 9.0,  -0.4, -0.6, -0.3, 9.0,
    -0.4, 0.6, -0.3, 9.0,  0.2, -0.6, 0.0, 9.0,  0.2, 0.6, 0.0, 9.0,
};
static const GLbyte strip_normals[] = {
    -60, 0, 110, -60, 0, 110, 0, 0, 127, 0, 0, 127, 60, 0, 110, 60, 0, 110,
};
static const GLfloat fan[] = {
    0.7, 0.0, 0.2,  1.2, -0.5, 0.0,  1.3, 0.1, 0.0,  1.0, 0.6, 0.0,  0.5, 0.55, 0.0,
};
static const GLubyte fan_colours[] = {
    255, 255, 255, 255,  255, 40, 40, 255,  40, 255, 40, 255,  40, 40, 255, 255,
    255, 255, 40, 255,
};
static const GLushort fan_short[] = {0, 1, 2, 0, 2, 3};
static const GLubyte fan_byte[] = {0, 3, 4};

static void display(void)
{
    GLfloat pos[] = {0.5, 1.0, 2.0, 0.0};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.5, 1.5, -1.0, 1.0, -5.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);

    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_DOUBLE, 4 * sizeof(GLdouble), strip);
    glNormalPointer(GL_BYTE, 0, strip_normals);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 6);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisable(GL_LIGHTING);

    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, fan);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, fan_colours);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, fan_short);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, fan_byte);

    glPushMatrix();
    glTranslatef(0.0, -0.75, 0.0);
    glBegin(GL_TRIANGLES);
    glArrayElement(0);
    glArrayElement(1);
    glArrayElement(3);
    glEnd();
    glPopMatrix();
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    snapshot();
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    snapshot_init(argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(300, 200);
    glutCreateWindow("client arrays");
    glEnable(GL_LIGHT0);
    glClearColor(0.1, 0.1, 0.1, 1.0);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
