//! The `glut*` entry points, with freeglut's C names and prototypes, over the window and
//! main loop of the parent module.

use super::*;

exports! { IMPLEMENTED;
    /// `glutInit(&argc, argv)`: starts GLUT's clock (`GLUT_ELAPSED_TIME`); the
    /// arguments are left as they are.
    fn glutInit(argc: *mut c_int, argv: *mut *mut c_char) {
        let _ = (argc, argv);
        glut(|g| g.start = Instant::now());
    }
    /// `glutInitDisplayMode(mode)`: GLUT_SINGLE or GLUT_DOUBLE decide which calls show a
    /// frame; the context always has RGBA8, 24-bit depth and 8-bit stencil buffers.
    fn glutInitDisplayMode(mode: c_uint) {
        glut(|g| g.display_mode = mode);
    }
    /// `glutInitWindowSize(width, height)`: freeglut's default is 300 x 300.
    fn glutInitWindowSize(width: c_int, height: c_int) {
        glut(|g| g.init_size = (width, height));
    }
    /// `glutInitWindowPosition(x, y)`: negative lets the window system choose.
    fn glutInitWindowPosition(x: c_int, y: c_int) {
        glut(|g| g.init_position = (x, y));
    }
    /// `glutCreateWindow(title)`: the window (number 1) and its current GL context;
    /// an X11 window when `DISPLAY` is set (off-screen, with a note, when it cannot
    /// open). One window only: a second call says so and returns 1.
    fn glutCreateWindow(title: *const c_char) -> c_int {
        let title = string(title);
        if glut(|g| g.window.is_some()) {
            eprintln!("illume: glutCreateWindow: one window only; \"{title}\" is window 1");
            return 1;
        }
        let ((w, h), (x, y)) = glut(|g| (g.init_size, g.init_position));
        let (w, h) = (w.max(1) as u32, h.max(1) as u32);
        state::make_current(w, h);
        let display = std::env::var_os("DISPLAY").is_some_and(|d| !d.is_empty());
        let native = if display {
            let position = (x >= 0 && y >= 0).then_some((x, y));
            match Native::open(&title, w, h, position) {
                Ok(n) => Some(n),
                Err(e) => {
                    eprintln!("illume: glutCreateWindow: no X11 window ({e}); drawing off-screen");
                    None
                }
            }
        } else {
            None
        };
        glut(|g| {
            g.window = Some(Win {
                width: w,
                height: h,
                title,
                redisplay: true,
                reshape: true,
                visible_told: false,
                native,
            });
        });
        1
    }
    /// `glutDestroyWindow(window)`: the window and its context go; the main loop ends.
    fn glutDestroyWindow(window: c_int) {
        if window == 1 && glut(|g| g.window.take().is_some()) {
            state::release();
        }
    }
    /// `glutGetWindow()`: 1 while the window exists, else 0.
    fn glutGetWindow() -> c_int {
        glut(|g| c_int::from(g.window.is_some()))
    }
    /// `glutSetWindowTitle(title)`.
    fn glutSetWindowTitle(title: *const c_char) {
        let title = string(title);
        glut(|g| {
            if let Some(w) = g.window.as_mut() {
                if let Some(n) = w.native.as_mut() {
                    n.set_title(&title);
                }
                w.title = title;
            }
        });
    }
    /// `glutDisplayFunc(callback)`.
    fn glutDisplayFunc(callback: Option<Display>) {
        if !glut(|g| g.window.is_some()) {
            no_window("glutDisplayFunc");
        }
        glut(|g| g.display = callback);
    }
    /// `glutReshapeFunc(callback)`.
    fn glutReshapeFunc(callback: Option<Reshape>) {
        glut(|g| g.reshape = callback);
    }
    /// `glutKeyboardFunc(callback)`: the key's character and the mouse position.
    fn glutKeyboardFunc(callback: Option<Keyboard>) {
        glut(|g| g.keyboard = callback);
    }
    /// `glutSpecialFunc(callback)`: GLUT_KEY_* and the mouse position.
    fn glutSpecialFunc(callback: Option<Special>) {
        glut(|g| g.special = callback);
    }
    /// `glutKeyboardUpFunc(callback)`: the character a released key typed.
    fn glutKeyboardUpFunc(callback: Option<Keyboard>) {
        glut(|g| g.keyboard_up = callback);
    }
    /// `glutSpecialUpFunc(callback)`: a special key released.
    fn glutSpecialUpFunc(callback: Option<Special>) {
        glut(|g| g.special_up = callback);
    }
    /// `glutMouseFunc(callback)`: button (GLUT_LEFT_BUTTON, _MIDDLE_, _RIGHT_), state
    /// (GLUT_DOWN, GLUT_UP) and position, polled once per pass of the main loop.
    fn glutMouseFunc(callback: Option<Mouse>) {
        glut(|g| g.mouse = callback);
    }
    /// `glutMotionFunc(callback)`: the pointer moved with a button down.
    fn glutMotionFunc(callback: Option<Motion>) {
        glut(|g| g.motion = callback);
    }
    /// `glutPassiveMotionFunc(callback)`: the pointer moved with no button down.
    fn glutPassiveMotionFunc(callback: Option<Motion>) {
        glut(|g| g.passive_motion = callback);
    }
    /// `glutCloseFunc(callback)`: called when the user closes the window.
    fn glutCloseFunc(callback: Option<Display>) {
        glut(|g| g.close = callback);
    }
    /// `glutWMCloseFunc(callback)`: freeglut's older name of `glutCloseFunc`.
    fn glutWMCloseFunc(callback: Option<Display>) {
        glut(|g| g.close = callback);
    }
    /// `glutGetModifiers()`: GLUT_ACTIVE_SHIFT, _CTRL, _ALT held, inside the keyboard,
    /// special and mouse callbacks (0 elsewhere, where freeglut warns).
    fn glutGetModifiers() -> c_int {
        glut(|g| g.modifiers)
    }
    /// `glutSetWindow(window)`: window 1 is the only one, and always current.
    fn glutSetWindow(window: c_int) {
        let _ = window;
    }
    /// `glutPostWindowRedisplay(window)`: [`glutPostRedisplay`] for window 1.
    fn glutPostWindowRedisplay(window: c_int) {
        if window == 1 {
            glutPostRedisplay();
        }
    }
    /// `glutIdleFunc(callback)`: called on each pass of the main loop; null removes it.
    fn glutIdleFunc(callback: Option<Display>) {
        glut(|g| g.idle = callback);
    }
    /// `glutVisibilityFunc(callback)`: told GLUT_VISIBLE once the window is shown.
    fn glutVisibilityFunc(callback: Option<Visibility>) {
        glut(|g| g.visibility = callback);
    }
    /// `glutTimerFunc(ms, callback, value)`: `callback(value)` once, `ms` from now.
    fn glutTimerFunc(ms: c_uint, callback: Option<Timer>, value: c_int) {
        if let Some(f) = callback {
            glut(|g| {
                g.timer_serial += 1;
                let due = Instant::now() + Duration::from_millis(u64::from(ms));
                g.timers.push((due, g.timer_serial, f, value));
            });
        }
    }
    /// `glutPostRedisplay()`: the display callback runs on the next pass.
    fn glutPostRedisplay() {
        let ok = glut(|g| match g.window.as_mut() {
            Some(w) => {
                w.redisplay = true;
                true
            }
            None => false,
        });
        if !ok {
            no_window("glutPostRedisplay");
        }
    }
    /// `glutSwapBuffers()`: the frame is shown (freeglut flushes first; a
    /// single-buffered window shows it through that flush).
    fn glutSwapBuffers() {
        with_gl(|gl| gl.flush());
        let double = glut(|g| g.display_mode & GLUT_DOUBLE != 0);
        if double {
            show_frame();
        } else {
            flushed();
        }
    }
    /// `glutMainLoop()`: see the module doc; exits with status 0 when it ends, unless
    /// GLUT_ACTION_ON_WINDOW_CLOSE says to return.
    fn glutMainLoop() {
        if !glut(|g| g.window.is_some()) {
            no_window("glutMainLoop");
        }
        main_loop();
        if glut(|g| g.action_on_close) == GLUT_ACTION_EXIT {
            std::process::exit(0);
        }
    }
    /// `glutMainLoopEvent()`: one pass of the main loop without the idle callback.
    fn glutMainLoopEvent() {
        main_loop_event();
    }
    /// `glutLeaveMainLoop()`: the main loop ends after this pass.
    fn glutLeaveMainLoop() {
        glut(|g| g.running = false);
    }
    /// `glutSetOption(what, value)`: GLUT_ACTION_ON_WINDOW_CLOSE (GLUT_ACTION_EXIT,
    /// GLUT_ACTION_GLUTMAINLOOP_RETURNS, GLUT_ACTION_CONTINUE_EXECUTION); other options
    /// are ignored.
    fn glutSetOption(what: c_uint, value: c_int) {
        if what as c_int == GLUT_ACTION_ON_WINDOW_CLOSE {
            glut(|g| g.action_on_close = value);
        }
    }
    /// `glutGet(what)`: the window's position, size and buffers, the initial settings,
    /// GLUT_ELAPSED_TIME (milliseconds since `glutInit`), GLUT_ACTION_ON_WINDOW_CLOSE,
    /// GLUT_SCREEN_WIDTH/HEIGHT (the window's size off-screen); -1 for others.
    fn glutGet(what: c_uint) -> c_int {
        glut(|g| {
            let (w, h) = g.window.as_ref().map_or((0, 0), |w| (w.width as c_int, w.height as c_int));
            match what {
                0x0064 | 0x0065 => 0,                       // GLUT_WINDOW_X, _Y
                0x0066 => w,                                // GLUT_WINDOW_WIDTH
                0x0067 => h,                                // GLUT_WINDOW_HEIGHT
                0x0068 => 32,                               // GLUT_WINDOW_BUFFER_SIZE
                0x0069 => 8,                                // GLUT_WINDOW_STENCIL_SIZE
                0x006A => 24,                               // GLUT_WINDOW_DEPTH_SIZE
                0x006B..=0x006E => 8,                       // GLUT_WINDOW_RED.._ALPHA_SIZE
                0x006F..=0x0072 => 0,                       // accumulation sizes
                0x0073 => c_int::from(g.display_mode & GLUT_DOUBLE != 0), // GLUT_WINDOW_DOUBLEBUFFER
                0x0074 => 1,                                // GLUT_WINDOW_RGBA
                0x0075 | 0x0076 => 0,                       // parent, children
                0x0078 | 0x0079 => 0,                       // samples, stereo
                0x00C8 => w.max(g.init_size.0),             // GLUT_SCREEN_WIDTH
                0x00C9 => h.max(g.init_size.1),             // GLUT_SCREEN_HEIGHT
                0x01F4 => g.init_position.0,
                0x01F5 => g.init_position.1,
                0x01F6 => g.init_size.0,
                0x01F7 => g.init_size.1,
                0x01F8 => g.display_mode as c_int,          // GLUT_INIT_DISPLAY_MODE
                0x01F9 => g.action_on_close,
                0x0190 => 1,                                // GLUT_DISPLAY_MODE_POSSIBLE
                0x02BC => g.start.elapsed().as_millis().min(c_int::MAX as u128) as c_int,
                _ => -1,
            }
        })
    }
    /// `glutSolidTeapot(size)`: freeglut 3's teapot.
    fn glutSolidTeapot(size: f64) {
        with_current(|c| {
            shape(c, || solid::teapot(size).positions.len(), |gl| gl.glut_solid_teapot(size));
            c.refresh_enabled();
        });
    }
    /// `glutSolidSphere(radius, slices, stacks)`.
    fn glutSolidSphere(radius: f64, slices: c_int, stacks: c_int) {
        with_current(|c| {
            shape(c, || solid::sphere(radius, slices, stacks).positions.len(), |gl| gl.glut_solid_sphere(radius, slices, stacks));
            c.refresh_enabled();
        });
    }
    /// `glutSolidTorus(inner, outer, sides, rings)`.
    fn glutSolidTorus(inner: f64, outer: f64, sides: c_int, rings: c_int) {
        with_current(|c| {
            shape(c, || solid::torus(inner, outer, sides, rings).positions.len(), |gl| gl.glut_solid_torus(inner, outer, sides, rings));
            c.refresh_enabled();
        });
    }
    /// `glutSolidCube(size)`.
    fn glutSolidCube(size: f64) {
        with_current(|c| {
            shape(c, || solid::cube(size).positions.len(), |gl| gl.glut_solid_cube(size));
            c.refresh_enabled();
        });
    }
    /// `glutWireSphere(radius, slices, stacks)`: freeglut 3's line strips and loops.
    fn glutWireSphere(radius: f64, slices: c_int, stacks: c_int) {
        with_current(|c| {
            shape(c, || Wire::sphere(radius, slices, stacks).vertex_count(), |gl| gl.glut_wire_sphere(radius, slices, stacks));
            c.refresh_enabled();
        });
    }
    /// `glutWireCone(base, height, slices, stacks)`.
    fn glutWireCone(base: f64, height: f64, slices: c_int, stacks: c_int) {
        with_current(|c| {
            shape(c, || Wire::cone(base, height, slices, stacks).vertex_count(), |gl| gl.glut_wire_cone(base, height, slices, stacks));
            c.refresh_enabled();
        });
    }
    /// `glutWireTorus(inner, outer, sides, rings)`.
    fn glutWireTorus(inner: f64, outer: f64, sides: c_int, rings: c_int) {
        with_current(|c| {
            shape(c, || Wire::torus(inner, outer, sides, rings).vertex_count(), |gl| gl.glut_wire_torus(inner, outer, sides, rings));
            c.refresh_enabled();
        });
    }
    /// `glutWireCube(size)`.
    fn glutWireCube(size: f64) {
        with_current(|c| {
            shape(c, || Wire::cube(size).vertex_count(), |gl| gl.glut_wire_cube(size));
            c.refresh_enabled();
        });
    }
    /// `glutWireTeapot(size)`: freeglut 3's 10 x 10 samples per patch.
    fn glutWireTeapot(size: f64) {
        with_current(|c| {
            shape(c, || Wire::teapot(size).vertex_count(), |gl| gl.glut_wire_teapot(size));
            c.refresh_enabled();
        });
    }
    /// `glutSolidCone(base, height, slices, stacks)`.
    fn glutSolidCone(base: f64, height: f64, slices: c_int, stacks: c_int) {
        with_current(|c| {
            shape(c, || solid::cone(base, height, slices, stacks).positions.len(), |gl| gl.glut_solid_cone(base, height, slices, stacks));
            c.refresh_enabled();
        });
    }
    /// `glutSolidCylinder(radius, height, slices, stacks)`: closed, from z = 0 to `height`.
    fn glutSolidCylinder(radius: f64, height: f64, slices: c_int, stacks: c_int) {
        with_current(|c| {
            shape(c, || solid::cylinder(radius, height, slices, stacks).positions.len(), |gl| gl.glut_solid_cylinder(radius, height, slices, stacks));
            c.refresh_enabled();
        });
    }
    /// `glutWireCylinder(radius, height, slices, stacks)`.
    fn glutWireCylinder(radius: f64, height: f64, slices: c_int, stacks: c_int) {
        with_current(|c| {
            shape(c, || Wire::cylinder(radius, height, slices, stacks).vertex_count(), |gl| gl.glut_wire_cylinder(radius, height, slices, stacks));
            c.refresh_enabled();
        });
    }
    /// `glutSolidTetrahedron()`: corners on the unit sphere, per-face normals.
    fn glutSolidTetrahedron() {
        with_current(|c| {
            shape(c, || solid::tetrahedron().positions.len(), |gl| gl.glut_solid_tetrahedron());
            c.refresh_enabled();
        });
    }
    /// `glutWireTetrahedron()`.
    fn glutWireTetrahedron() {
        with_current(|c| {
            shape(c, || Wire::tetrahedron().vertex_count(), |gl| gl.glut_wire_tetrahedron());
            c.refresh_enabled();
        });
    }
    /// `glutSolidOctahedron()`.
    fn glutSolidOctahedron() {
        with_current(|c| {
            shape(c, || solid::octahedron().positions.len(), |gl| gl.glut_solid_octahedron());
            c.refresh_enabled();
        });
    }
    /// `glutWireOctahedron()`.
    fn glutWireOctahedron() {
        with_current(|c| {
            shape(c, || Wire::octahedron().vertex_count(), |gl| gl.glut_wire_octahedron());
            c.refresh_enabled();
        });
    }
    /// `glutSolidDodecahedron()`: round the cube `(+-1, +-1, +-1)`.
    fn glutSolidDodecahedron() {
        with_current(|c| {
            shape(c, || solid::dodecahedron().positions.len(), |gl| gl.glut_solid_dodecahedron());
            c.refresh_enabled();
        });
    }
    /// `glutWireDodecahedron()`.
    fn glutWireDodecahedron() {
        with_current(|c| {
            shape(c, || Wire::dodecahedron().vertex_count(), |gl| gl.glut_wire_dodecahedron());
            c.refresh_enabled();
        });
    }
    /// `glutSolidIcosahedron()`.
    fn glutSolidIcosahedron() {
        with_current(|c| {
            shape(c, || solid::icosahedron().positions.len(), |gl| gl.glut_solid_icosahedron());
            c.refresh_enabled();
        });
    }
    /// `glutWireIcosahedron()`.
    fn glutWireIcosahedron() {
        with_current(|c| {
            shape(c, || Wire::icosahedron().vertex_count(), |gl| gl.glut_wire_icosahedron());
            c.refresh_enabled();
        });
    }
    /// `glutSolidRhombicDodecahedron()`.
    fn glutSolidRhombicDodecahedron() {
        with_current(|c| {
            shape(c, || solid::rhombic_dodecahedron().positions.len(), |gl| gl.glut_solid_rhombic_dodecahedron());
            c.refresh_enabled();
        });
    }
    /// `glutWireRhombicDodecahedron()`.
    fn glutWireRhombicDodecahedron() {
        with_current(|c| {
            shape(c, || Wire::rhombic_dodecahedron().vertex_count(), |gl| gl.glut_wire_rhombic_dodecahedron());
            c.refresh_enabled();
        });
    }
    /// `glutSolidSierpinskiSponge(num_levels, offset, scale)`: `offset` is 3 doubles; a
    /// null `offset` draws nothing (freeglut would read through it).
    fn glutSolidSierpinskiSponge(num_levels: c_int, offset: *const f64, scale: f64) {
        if let Some(offset) = three_doubles(offset) {
            with_current(|c| {
                shape(c, || solid::sierpinski_sponge(num_levels, offset, scale).positions.len(), |gl| gl.glut_solid_sierpinski_sponge(num_levels, offset, scale));
                c.refresh_enabled();
            });
        }
    }
    /// `glutWireSierpinskiSponge(num_levels, offset, scale)`: as the solid one.
    fn glutWireSierpinskiSponge(num_levels: c_int, offset: *const f64, scale: f64) {
        if let Some(offset) = three_doubles(offset) {
            with_current(|c| {
                shape(c, || Wire::sierpinski_sponge(num_levels, offset, scale).vertex_count(), |gl| gl.glut_wire_sierpinski_sponge(num_levels, offset, scale));
                c.refresh_enabled();
            });
        }
    }
}

/// freeglut's font handles are the addresses of these (`GLUT_BITMAP_HELVETICA_18` is
/// `&glutBitmapHelvetica18`); they must exist for programs that name a font to load.
/// The text calls themselves are only named.
macro_rules! fonts {
    ($($name:ident)*) => {
        $(
            #[unsafe(no_mangle)]
            #[allow(non_upper_case_globals)]
            static $name: [usize; 1] = [0];
        )*
    };
}
fonts! {
    glutStrokeRoman glutStrokeMonoRoman glutBitmap9By15 glutBitmap8By13
    glutBitmapTimesRoman10 glutBitmapTimesRoman24 glutBitmapHelvetica10
    glutBitmapHelvetica12 glutBitmapHelvetica18
}
