/* Face normals against vertex normals, both Gouraud-shaded, with glBegin(GL_TRIANGLES):
 * the same 12 x 6 sphere on the left with one normal per triangle, on the right with
 * the normal of each vertex. */
#include <math.h>
#include <GL/glut.h>
#include "snapshot.h"

#define PI 3.14159265358979f
#define SLICES 12
#define STACKS 6

static void point(int i, int j, float p[3])
{
    float theta = 2.0f * PI * i / SLICES, phi = PI * j / STACKS;
    p[0] = sinf(phi) * cosf(theta);
    p[1] = cosf(phi);
    p[2] = -sinf(phi) * sinf(theta);
}

static void triangle(const float *a, const float *b, const float *c, int face)
{
    if (face) {
        float u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        float v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        float n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                      u[0] * v[1] - u[1] * v[0]};
        float l = sqrtf(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if (l == 0.0f)
            return;
        glNormal3f(n[0] / l, n[1] / l, n[2] / l);
        glVertex3fv(a);
        glVertex3fv(b);
        glVertex3fv(c);
    } else {
        glNormal3fv(a);
        glVertex3fv(a);
        glNormal3fv(b);
        glVertex3fv(b);
        glNormal3fv(c);
        glVertex3fv(c);
    }
}

static void sphere(int face)
{
    glBegin(GL_TRIANGLES);
    for (int j = 0; j < STACKS; j++)
        for (int i = 0; i < SLICES; i++) {
            float a[3], b[3], c[3], d[3];
            point(i, j, a);
            point(i, j + 1, b);
            point(i + 1, j + 1, c);
            point(i + 1, j, d);
            triangle(a, b, c, face);
            triangle(a, c, d, face);
        }
    glEnd();
}

static void display(void)
{
    GLfloat pos[] = {1.0, 1.0, 2.0, 0.0};
    GLfloat spec[] = {0.6, 0.6, 0.6, 1.0};
    GLfloat gold[] = {0.8, 0.6, 0.2, 1.0};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(35.0, 2.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.5, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, gold);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0);
    glPushMatrix();
    glTranslatef(-1.2, 0.0, 0.0);
    sphere(1);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.2, 0.0, 0.0);
    sphere(0);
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
    glutCreateWindow("face and vertex normals");
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
