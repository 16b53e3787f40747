/* What the tests add to the lecture's programs: with an output path as argv[1], the
 * program writes its window as a binary PPM (glReadPixels, rows flipped to top-down)
 * once the frame numbered SNAPSHOT_FRAME (default 1) has been drawn, then exits. Without
 * an argument the program runs as written. */
#ifndef SNAPSHOT_H
#define SNAPSHOT_H
#include <stdio.h>
#include <stdlib.h>
#include <GL/glut.h>

#ifndef SNAPSHOT_FRAME
#define SNAPSHOT_FRAME 1
#endif

static const char *snapshot_path;
static int snapshot_frames;

static void snapshot_init(int argc, char **argv)
{
    snapshot_path = argc > 1 ? argv[1] : NULL;
}

/* Call at the end of the display callback, after drawing, before swapping. */
static void snapshot(void)
{
    if (!snapshot_path || ++snapshot_frames < SNAPSHOT_FRAME)
        return;
    int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);
    unsigned char *px = malloc((size_t)w * h * 3);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, px);
    FILE *f = fopen(snapshot_path, "wb");
    if (!f) {
        perror(snapshot_path);
        exit(2);
    }
    fprintf(f, "P6\n%d %d\n255\n", w, h);
    for (int y = h - 1; y >= 0; y--)
        fwrite(px + (size_t)y * w * 3, 3, (size_t)w, f);
    fclose(f);
    free(px);
    exit(0);
}
#endif
