/* Bad calls: each prints the error glGetError() reports after it. None may crash. */
#include <stdio.h>
#include <GL/glut.h>

static void report(const char *what)
{
    printf("%s: 0x%04X\n", what, glGetError());
}

int main(int argc, char **argv)
{
    GLfloat v[9] = {0};
    GLubyte pixel[4];
    glutInit(&argc, argv);
    glutInitWindowSize(16, 16);
    glutCreateWindow("errors");

    glEnd();
    report("glEnd without glBegin");
    glLightfv(GL_LIGHT0, GL_POSITION, NULL);
    report("glLightfv(NULL)");
    glLightfv(GL_LIGHT0, 0x9999, NULL);
    report("glLightfv(bad pname, NULL)");
    glEnable(0x1234);
    report("glEnable(0x1234)");
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 95.0f);
    report("glLightf(SPOT_CUTOFF, 95)");
    glMaterialfv(GL_FRONT, GL_SHININESS, NULL);
    report("glMaterialfv(SHININESS, NULL)");
    glGetFloatv(GL_MODELVIEW_MATRIX, NULL);
    report("glGetFloatv(NULL)");
    glGetFloatv(0x9999, v);
    report("glGetFloatv(bad pname)");
    glBegin(GL_TRIANGLES);
    glBegin(GL_TRIANGLES);
    glEnd();
    report("glBegin inside glBegin");
    glVertex3fv(NULL);
    report("glVertex3fv(NULL)");
    glLoadMatrixf(NULL);
    report("glLoadMatrixf(NULL)");
    glVertexPointer(5, GL_FLOAT, 0, v);
    report("glVertexPointer(size 5)");
    glVertexPointer(3, GL_BYTE, 0, v);
    report("glVertexPointer(GL_BYTE)");
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, v);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, NULL);
    report("glDrawElements(NULL)");
    glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, v);
    report("glDrawElements(GL_FLOAT indices)");
    glBegin(GL_TRIANGLES);
    glArrayElement(0);
    glArrayElement(1);
    glArrayElement(2);
    glEnd();
    report("glArrayElement in glBegin");
    glDrawElements(0x1234, 3, GL_UNSIGNED_INT, NULL);
    report("glDrawElements(bad mode, NULL)");
    glDisableClientState(GL_VERTEX_ARRAY);
    glPopMatrix();
    report("glPopMatrix at depth 1");
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    report("glReadPixels(NULL)");
    const GLubyte *s = glGetString(0x1234);
    printf("glGetString(0x1234): %s 0x%04X\n", s ? "not null" : "null", glGetError());
    glAccum(GL_ACCUM, 1.0f);
    report("glAccum");
    glAccum(GL_ACCUM, 1.0f);
    report("glAccum again");
    gluSphere(NULL, 1.0, 8, 8);
    report("gluSphere(NULL)");
    glutSolidSphere(1.0, -1, 8);
    report("glutSolidSphere(-1 slices)");
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
    report("no error left");
    return 0;
}
