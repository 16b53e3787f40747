use illume_gl::*;
use illume_mesa::MesaGl;
fn probe(gl: &mut dyn Gl, cw: bool, face: u32, mode: u32, two: bool, shin: f32) -> [u8; 4] {
    gl.clear(COLOR_BUFFER_BIT);
    gl.enable(LIGHTING);
    gl.enable(LIGHT0);
    gl.light_modeli(LIGHT_MODEL_TWO_SIDE, i32::from(two));
    gl.materialf(FRONT_AND_BACK, SHININESS, shin);
    gl.color_material(face, mode);
    gl.enable(COLOR_MATERIAL);
    gl.begin(TRIANGLES);
    gl.normal3f(0.0, 0.0, 1.0);
    let v = if cw {
        [[-1.0f32, -1.0], [-1.0, 3.0], [3.0, -1.0]]
    } else {
        [[-1.0, -1.0], [3.0, -1.0], [-1.0, 3.0]]
    };
    for (i, p) in v.iter().enumerate() {
        let c = [[0.2f32, 0.9, 0.1], [0.3, 0.8, 0.0], [0.1, 0.7, 0.2]][i];
        gl.color3f(c[0], c[1], c[2]);
        gl.vertex2f(p[0], p[1]);
    }
    gl.end();
    let mut px = [0u8; 4];
    gl.read_pixels(4, 4, 1, 1, RGBA, UNSIGNED_BYTE, &mut px);
    px
}
#[test]
fn probe_mesa() {
    for cw in [false, true] {
        for face in [FRONT, BACK, FRONT_AND_BACK] {
            for mode in [SPECULAR, DIFFUSE, AMBIENT_AND_DIFFUSE, EMISSION] {
                for two in [false, true] {
                    for shin in [1.0, 93.0] {
                        let a = probe(
                            &mut Context::with_threads(8, 8, Some(1)),
                            cw,
                            face,
                            mode,
                            two,
                            shin,
                        );
                        let b = probe(&mut MesaGl::new(8, 8).unwrap(), cw, face, mode, two, shin);
                        if a != b {
                            eprintln!(
                                "DIFF cw {cw} face {face:#x} mode {mode:#x} two {two} shin {shin}: illume {a:?} mesa {b:?}"
                            );
                        }
                    }
                }
            }
        }
    }
}
