/* The lecture's lighting example: a blue, shiny teapot under one positional white
 * light, single-buffered. Keys and buttons are printed; ESC or 'q' leaves the main loop. */
#include <GL/freeglut.h>
#include "snapshot.h"

static void display(void)
{
    GLfloat light_ambient[] = {0.0, 0.0, 0.0, 1.0};
    GLfloat light_diffuse[] = {1.0, 1.0, 1.0, 1.0};
    GLfloat light_specular[] = {1.0, 1.0, 1.0, 1.0};
    GLfloat light_position[] = {0.0, 10.0, 10.0, 1.0};
    GLfloat mat_diffuse[] = {0.0, 0.0, 1.0, 1.0};
    GLfloat mat_specular[] = {1.0, 1.0, 1.0, 1.0};

    glClearColor(0.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glLightfv(GL_LIGHT0, GL_AMBIENT, light_ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, light_diffuse);
    glLightfv(GL_LIGHT0, GL_SPECULAR, light_specular);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 50.0);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.5, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(5.0, 3.0, 2.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glTranslatef(0.0, 1.2, 0.0);
    glRotatef(30.0, 0.0, 1.0, 0.0);
    glutSolidTeapot(1.0);
    snapshot();
    glFlush();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    printf("key %c\n", key);
    fflush(stdout);
    if (key == 27 || key == 'q')
        glutLeaveMainLoop();
}

static void keyboard_up(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    printf("key up %c\n", key);
    fflush(stdout);
}

static void special(int key, int x, int y)
{
    (void)x;
    (void)y;
    printf("special %d\n", key);
    fflush(stdout);
}

static void special_up(int key, int x, int y)
{
    (void)x;
    (void)y;
    printf("special up %d\n", key);
    fflush(stdout);
}

static void mouse(int button, int state, int x, int y)
{
    printf("mouse %d %d at %d %d\n", button, state, x, y);
    fflush(stdout);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    snapshot_init(argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(360, 240);
    glutCreateWindow("teapot");
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);
    glutSpecialUpFunc(special_up);
    glutKeyboardUpFunc(keyboard_up);
    glutMouseFunc(mouse);
    glutMainLoop();
    return 0;
}
