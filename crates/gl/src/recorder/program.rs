//! The GLUT program around the recorded calls ([`Recorder::finish`]): includes, error
//! and query helpers, the client arrays, the display function, `main`.

use super::*;

/// The program's start: includes and the error check.
pub(super) const PROLOGUE: &str = r#"/* A GL 1.x program recorded by illume (illume_gl::Recorder).
 * Build: gcc -Wall scene.c -lglut -lGLU -lGL -lm
 * Run:   ./a.out out.ppm   (draws once, writes the window as a binary PPM, exits) */
#include <GL/freeglut.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static const char *out_path;

static const char *error_name(GLenum e)
{
    switch (e) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "an unknown error";
    }
}

/* glGetError() at a recorded point: an error is printed on stderr. */
static void check_error(const char *where)
{
    GLenum e = glGetError();
    if (e != GL_NO_ERROR)
        fprintf(stderr, "%s: glGetError() = %s (0x%04X)\n", where, error_name(e), e);
}
"#;

/// Prints a float query's answer.
pub(super) const SHOW_FLOATS: &str = r#"
static void show_floats(const char *what, const GLfloat *v, int n)
{
    fprintf(stderr, "%s =", what);
    for (int i = 0; i < n; i++)
        fprintf(stderr, " %.9g", v[i]);
    fputc('\n', stderr);
}
"#;

/// Prints an integer or boolean query's answer.
pub(super) const SHOW_INTS: &str = r#"
static void show_ints(const char *what, const GLint *v, int n)
{
    fprintf(stderr, "%s =", what);
    for (int i = 0; i < n; i++)
        fprintf(stderr, " %d", v[i]);
    fputc('\n', stderr);
}
"#;

/// The display function and `main` (`@W@` and `@H@` the window size).
pub(super) const EPILOGUE: &str = r#"
/* The window as a binary PPM (P6, rows top-down) at out_path. */
static void write_ppm(void)
{
    const int w = @W@, h = @H@;
    GLubyte *rgb = malloc((size_t)w * (size_t)h * 3 + 1);
    if (rgb == NULL) {
        fprintf(stderr, "out of memory\n");
        exit(1);
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    check_error("glReadPixels of the window");
    FILE *f = fopen(out_path, "wb");
    if (f == NULL) {
        perror(out_path);
        exit(1);
    }
    fprintf(f, "P6\n%d %d\n255\n", w, h);
    for (int y = h - 1; y >= 0; y--)
        fwrite(rgb + (size_t)y * (size_t)w * 3, 3, (size_t)w, f);
    if (fclose(f) != 0) {
        perror(out_path);
        exit(1);
    }
    free(rgb);
}

static void display(void)
{
    draw();
    glFinish();
    check_error("at the end of the recorded calls");
    write_ppm();
    exit(0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    if (argc < 2) {
        fprintf(stderr, "usage: %s OUT.ppm\n", argv[0]);
        return 2;
    }
    out_path = argv[1];
    glutInitDisplayMode(GLUT_RGBA | GLUT_ALPHA | GLUT_DEPTH | GLUT_STENCIL | GLUT_SINGLE);
    glutInitWindowSize(@W@, @H@);
    if (glutGet(GLUT_SCREEN_WIDTH) < @W@ || glutGet(GLUT_SCREEN_HEIGHT) < @H@)
        fprintf(stderr, "warning: the window is larger than the screen; pixels outside it are undefined\n");
    glutCreateWindow("illume");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
"#;

impl Recorder {
    /// The complete C program: includes, the client arrays, the display function with
    /// the recorded calls, and `main` (see [`Recorder`]).
    #[must_use]
    pub fn finish(self) -> String {
        let (w, h) = (self.width, self.height);
        let mut c = String::new();
        c.push_str(PROLOGUE);
        if self.uses_floats {
            c.push_str(SHOW_FLOATS);
        }
        if self.uses_ints {
            c.push_str(SHOW_INTS);
        }
        if !self.statics.is_empty() {
            c.push_str("\n/* Client arrays and indices. */\n");
            c.push_str(&self.statics);
        }
        c.push_str("\n/* The recorded calls. */\nstatic void draw(void)\n{\n");
        for line in self.body.lines() {
            let _ = writeln!(c, "    {line}");
        }
        c.push_str("}\n");
        let _ = write!(
            c,
            "{}",
            EPILOGUE
                .replace("@W@", &w.to_string())
                .replace("@H@", &h.to_string())
        );
        c
    }
}
