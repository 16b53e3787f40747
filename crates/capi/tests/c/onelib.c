/* GL, GLU and GLUT reach one library: lists the loaded objects (one line each) and shows
 * that state set through GLUT (the window) and GL (the clear colour) is one context's. */
#define _GNU_SOURCE
#include <link.h>
#include <stdio.h>
#include <GL/glut.h>

static int list(struct dl_phdr_info *info, size_t size, void *data)
{
    (void)size;
    (void)data;
    if (info->dlpi_name && info->dlpi_name[0])
        printf("object %s\n", info->dlpi_name);
    return 0;
}

int main(int argc, char **argv)
{
    GLfloat c[4] = {0};
    glutInit(&argc, argv);
    glutInitWindowSize(64, 48);
    glutCreateWindow("one library");
    GLUquadric *q = gluNewQuadric();
    gluDeleteQuadric(q);
    glClearColor(0.25, 0.5, 0.75, 1.0);
    glGetFloatv(GL_COLOR_CLEAR_VALUE, c);
    printf("clear colour %.2f %.2f %.2f %.2f\n", c[0], c[1], c[2], c[3]);
    printf("window %d size %d %d\n", glutGetWindow(), glutGet(GLUT_WINDOW_WIDTH),
           glutGet(GLUT_WINDOW_HEIGHT));
    dl_iterate_phdr(list, NULL);
    return 0;
}
