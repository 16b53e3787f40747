/* benches/scenes/gouraud-3lights.toml as a C program draws it: a floor of 16 x 16 quads
 * between glBegin and glEnd and glutSolidTeapot(1.2), Gouraud, three lights
 * (directional, positional, attenuated spot). */
#include "bench.h"

static void init(void) {}

static void light(GLenum id, const GLfloat *position, const GLfloat *diffuse, const GLfloat *specular)
{
    glEnable(id);
    glLightfv(id, GL_POSITION, position);
    glLightfv(id, GL_DIFFUSE, diffuse);
    glLightfv(id, GL_SPECULAR, specular);
}

static void material(const GLfloat *diffuse, const GLfloat *specular, GLfloat shininess)
{
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, shininess);
}

static void draw(void)
{
    static const GLfloat ambient[] = {0.1, 0.1, 0.1, 1}, black[] = {0, 0, 0, 1};
    static const GLfloat p0[] = {-1, 1, 1, 0}, d0[] = {0.6, 0.6, 0.6, 1}, s0[] = {1, 1, 1, 1};
    static const GLfloat p1[] = {3, 3, 2, 1}, d1[] = {0.4, 0.3, 0.2, 1}, s1[] = {0.5, 0.5, 0.5, 1};
    static const GLfloat p2[] = {0, 4, 0, 1}, d2[] = {0.3, 0.3, 0.5, 1}, down[] = {0, -1, 0};
    static const GLfloat floor_d[] = {0.7, 0.7, 0.7, 1}, floor_s[] = {0.3, 0.3, 0.3, 1};
    static const GLfloat pot_d[] = {0.2, 0.3, 0.8, 1}, pot_s[] = {1, 1, 1, 1};
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40, (double)WIDTH / HEIGHT, 1, 40);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0, 3, 6, 0, 0.6, 0, 0, 1, 0);
    glEnable(GL_LIGHTING);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    light(GL_LIGHT0, p0, d0, s0);
    light(GL_LIGHT1, p1, d1, s1);
    light(GL_LIGHT2, p2, d2, black);
    glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, down);
    glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 40);
    glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 4);
    glLightf(GL_LIGHT2, GL_LINEAR_ATTENUATION, 0.1);

    material(floor_d, floor_s, 20);
    glNormal3f(0, 1, 0);
    glBegin(GL_QUADS);
    for (int i = 0; i < 16; i++)
        for (int j = 0; j < 16; j++) {
            GLfloat x0 = -5 + 10.0f * i / 16, x1 = -5 + 10.0f * (i + 1) / 16;
            GLfloat z0 = -5 + 10.0f * j / 16, z1 = -5 + 10.0f * (j + 1) / 16;
            glVertex3f(x0, 0, z0);
            glVertex3f(x0, 0, z1);
            glVertex3f(x1, 0, z1);
            glVertex3f(x1, 0, z0);
        }
    glEnd();

    material(pot_d, pot_s, 50);
    glPushMatrix();
    glTranslatef(0, 1, 0);
    glRotatef(30, 0, 1, 0);
    glutSolidTeapot(1.2);
    glPopMatrix();
}
