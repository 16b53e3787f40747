/* The frame loop of the C benchmarks (`cargo xtask bench --c-abi`): a GLUT program whose
 * display callback clears, calls the program's `draw`, then glFinish and a glReadPixels
 * of the whole 1920x1080 frame, timed from the clear to the read; glutSwapBuffers after
 * the timed part. `./prog N` times N frames after 3 warm-up ones and prints
 * "RENDERER: M ms/frame (median of N; min T)", then exits.
 *
 * The same binary runs on Mesa (its libGL, under an X server) and, not even relinked, on
 * illume (LD_LIBRARY_PATH=target/capi, off-screen without DISPLAY). C99 and POSIX
 * (clock_gettime). */
#define _POSIX_C_SOURCE 200809L
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#define WIDTH 1920
#define HEIGHT 1080

/* The program's frame after glClear: projection, lights, objects. */
static void draw(void);
/* Called once before the first frame. */
static void init(void);

static int frames, done;
static double *times;
static unsigned char *pixels;

static double now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

static int by_value(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static void display(void)
{
    double start = now_ms();
    glViewport(0, 0, WIDTH, HEIGHT);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw();
    glFinish();
    glReadPixels(0, 0, WIDTH, HEIGHT, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    double end = now_ms();
    if (done >= 3)
        times[done - 3] = end - start;
    done++;
    glutSwapBuffers();
    if (done == frames + 3) {
        qsort(times, frames, sizeof *times, by_value);
        printf("%s: %.3f ms/frame (median of %d; min %.3f)\n",
               (const char *)glGetString(GL_RENDERER), times[frames / 2], frames, times[0]);
        exit(0);
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    frames = argc > 1 ? atoi(argv[1]) : 20;
    if (frames < 1) {
        fprintf(stderr, "usage: %s FRAMES (at least 1)\n", argv[0]);
        return 2;
    }
    times = malloc(sizeof *times * frames);
    pixels = malloc(4 * WIDTH * HEIGHT);
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH | GLUT_DOUBLE);
    glutInitWindowSize(WIDTH, HEIGHT);
    glutCreateWindow(argv[0]);
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
