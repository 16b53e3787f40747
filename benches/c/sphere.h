/* The sphere of benches/scenes/dense.toml for dense.c and immediate.c: 512 x 256, radius
 * 1.3, as positions, normals and triangle indices (built by `init`), and the frame's
 * state (`sphere_state`): gluPerspective(40), the eye at (0, 0, 4), one directional light,
 * the red material of shininess 60. Include after bench.h. */
#include <math.h>

#define PI 3.14159265358979323846
#define SLICES 512
#define STACKS 256

static GLfloat *positions, *normals;
static GLuint *indices;
static int count;

static void init(void)
{
    int k = 0, vertices = (SLICES + 1) * (STACKS + 1);
    positions = malloc(sizeof(GLfloat) * 3 * vertices);
    normals = malloc(sizeof(GLfloat) * 3 * vertices);
    for (int i = 0; i <= STACKS; i++)
        for (int j = 0; j <= SLICES; j++, k++) {
            double theta = PI * i / STACKS, phi = 2 * PI * j / SLICES;
            double n[3] = {sin(theta) * cos(phi), cos(theta), -sin(theta) * sin(phi)};
            for (int c = 0; c < 3; c++) {
                normals[3 * k + c] = n[c];
                positions[3 * k + c] = 1.3 * n[c];
            }
        }
    indices = malloc(sizeof(GLuint) * 6 * SLICES * STACKS);
    for (int i = 0; i < STACKS; i++)
        for (int j = 0; j < SLICES; j++) {
            GLuint a = i * (SLICES + 1) + j, b = a + SLICES + 1;
            GLuint quad[6] = {a, b, a + 1, a + 1, b, b + 1};
            for (int t = 0; t < 6; t++)
                indices[count++] = quad[t];
        }
}

/* The frame's state: projection, camera, the light, the material. */
static void sphere_state(void)
{
    static const GLfloat light[] = {-1, 1, 1, 0}, white[] = {1, 1, 1, 1};
    static const GLfloat diffuse[] = {0.7, 0.3, 0.3, 1}, specular[] = {0.8, 0.8, 0.8, 1};
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40, (double)WIDTH / HEIGHT, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0, 0, 4, 0, 0, 0, 0, 1, 0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 60);
}
