//! A catalogue of bad scene files, one test each: every error names the file, the line,
//! the column, the field's dotted path, and says what was expected and found.

use std::path::Path;

use illume_scene::{ErrorKind, SceneError, load, parse};

const FILE: &str = "cases/bad.toml";

/// Parses `text`, which must fail with `kind` at the first occurrence of `at` (which must
/// occur exactly once), in `field`, with a reason containing every one of `says`.
fn check(text: &str, kind: ErrorKind, field: &str, at: &str, says: &[&str]) -> SceneError {
    assert_eq!(
        text.matches(at).count(),
        1,
        "marker {at:?} must occur once in {text:?}"
    );
    let offset = text.find(at).unwrap();
    let line = text[..offset].matches('\n').count() + 1;
    let column = text[..offset].rsplit('\n').next().unwrap().chars().count() + 1;
    let e = match parse(text, Path::new(FILE)) {
        Ok(_) => panic!("expected an error for {text:?}"),
        Err(e) => e,
    };
    assert_eq!(e.kind, kind, "{}", e.message);
    assert_eq!(
        (e.line as usize, e.column as usize),
        (line, column),
        "{}",
        e.message
    );
    assert_eq!(e.field, field, "{}", e.message);
    assert!(
        e.message
            .starts_with(&format!("{FILE}:{line}:{column}: {field}: ")),
        "{}",
        e.message
    );
    assert_eq!(e.to_string(), e.message);
    for s in says {
        assert!(
            e.reason.contains(s),
            "{:?} does not contain {s:?}",
            e.message
        );
    }
    e
}

const SPHERE: &str = "[[object]]\nmesh = { shape = \"sphere\" }\n";

// --- Not TOML ---

#[test]
fn unterminated_string_is_a_syntax_error() {
    let e = parse(
        "[output]\nwidth = 640\nbackground = \"black\n",
        Path::new(FILE),
    )
    .unwrap_err();
    assert_eq!(e.kind, ErrorKind::Syntax);
    assert_eq!(e.line, 3);
    assert!(e.message.starts_with("cases/bad.toml:3:"), "{}", e.message);
    assert!(e.reason.contains("not valid TOML"), "{}", e.message);
}

#[test]
fn unclosed_table_header_is_a_syntax_error() {
    let e = parse("\n[output\nwidth = 1\n", Path::new(FILE)).unwrap_err();
    assert_eq!((e.kind, e.line), (ErrorKind::Syntax, 2), "{}", e.message);
}

#[test]
fn duplicate_toml_key_is_a_syntax_error() {
    let e = parse("[output]\nwidth = 1\nwidth = 2\n", Path::new(FILE)).unwrap_err();
    assert_eq!((e.kind, e.line), (ErrorKind::Syntax, 3), "{}", e.message);
}

// --- Unknown or misspelt fields ---

#[test]
fn unknown_section_suggests_the_closest() {
    check(
        "[outptu]\nwidth = 1\n",
        ErrorKind::UnknownField,
        "outptu",
        "outptu",
        &["did you mean `output`?"],
    );
}

#[test]
fn misspelt_light_field() {
    check(
        "[[light]]\nid = 0\n[[light]]\nid = 1\nspot_cutof = 10\n",
        ErrorKind::UnknownField,
        "light[1].spot_cutof",
        "spot_cutof",
        &["unknown field `spot_cutof`", "`spot_cutoff`"],
    );
}

#[test]
fn misspelt_material_field() {
    check(
        "[[object]]\nmesh = { shape = \"cube\" }\nmaterial = { shinyness = 3 }\n",
        ErrorKind::UnknownField,
        "object[0].material.shinyness",
        "shinyness",
        &["`shininess`"],
    );
}

#[test]
fn unknown_field_far_from_every_name_lists_them() {
    check(
        "[camera]\nzoom = 2\n",
        ErrorKind::UnknownField,
        "camera.zoom",
        "zoom",
        &["expected one of: eye, center, up"],
    );
}

#[test]
fn shape_parameter_of_another_shape() {
    check(
        "[[object]]\nmesh = { shape = \"cube\", radius = 2 }\n",
        ErrorKind::UnknownField,
        "object[0].mesh.radius",
        "radius",
        &["`radius`", "size"],
    );
}

#[test]
fn misspelt_transform_step() {
    check(
        "[[object]]\nmesh = { shape = \"cube\" }\ntransform = [{ translat = [1, 2, 3] }]\n",
        ErrorKind::UnknownField,
        "object[0].transform[0].translat",
        "translat",
        &["`translate`"],
    );
}

// --- Wrong types ---

#[test]
fn string_where_an_integer_is_needed() {
    check(
        "[output]\nwidth = \"640\"\n",
        ErrorKind::WrongType,
        "output.width",
        "\"640\"",
        &["expected an integer", "a string"],
    );
}

#[test]
fn float_where_an_integer_is_needed() {
    check(
        "[output]\nheight = 480.0\n",
        ErrorKind::WrongType,
        "output.height",
        "480.0",
        &["expected an integer", "a float `480.0`"],
    );
}

#[test]
fn integer_where_a_boolean_is_needed() {
    check(
        &format!("{SPHERE}normalize = 1\n"),
        ErrorKind::WrongType,
        "object[0].normalize",
        "1\n",
        &["a boolean"],
    );
}

#[test]
fn light_as_a_plain_table() {
    check(
        "[light]\nid = 0\n",
        ErrorKind::WrongType,
        "light",
        "[light]",
        &["an array of tables ([[light]])"],
    );
}

#[test]
fn string_component_in_a_vector() {
    check(
        "[camera]\neye = [0, \"one\", 5]\n",
        ErrorKind::WrongType,
        "camera.eye[1]",
        "\"one\"",
        &["a number"],
    );
}

#[test]
fn scale_given_as_a_string() {
    check(
        &format!("{SPHERE}transform = [{{ scale = \"big\" }}]\n"),
        ErrorKind::WrongType,
        "object[0].transform[0].scale",
        "\"big\"",
        &["a number or an array of 3 numbers"],
    );
}

// --- Wrong lengths ---

#[test]
fn rgba_with_three_components() {
    check(
        "[light_model]\nambient = [0.1, 0.1, 0.1]\n",
        ErrorKind::WrongLength,
        "light_model.ambient",
        "[0.1",
        &["an array of 4 numbers", "3 items"],
    );
}

#[test]
fn light_position_with_three_components() {
    check(
        "[[light]]\nid = 0\nposition = [1, 2, 3]\n",
        ErrorKind::WrongLength,
        "light[0].position",
        "[1, 2, 3]",
        &["4 numbers"],
    );
}

#[test]
fn translate_with_two_components() {
    check(
        &format!("{SPHERE}transform = [{{ translate = [1, 2] }}]\n"),
        ErrorKind::WrongLength,
        "object[0].transform[0].translate",
        "[1, 2]",
        &["3 numbers", "2 items"],
    );
}

// --- NaN and infinity ---

#[test]
fn nan_in_a_light_position() {
    check(
        "[[light]]\nid = 2\nposition = [nan, 1, 1, 0]\n",
        ErrorKind::NotFinite,
        "light[0].position[0]",
        "nan",
        &["finite", "nan"],
    );
}

#[test]
fn infinite_shininess() {
    check(
        &format!("{SPHERE}material = {{ shininess = +inf }}\n"),
        ErrorKind::NotFinite,
        "object[0].material.shininess",
        "+inf",
        &["finite"],
    );
}

#[test]
fn number_too_large_for_f32() {
    check(
        "[camera]\neye = [1e39, 0, 0]\n",
        ErrorKind::NotFinite,
        "camera.eye[0]",
        "1e39",
        &["f32"],
    );
}

// --- Values outside their rule ---

#[test]
fn width_zero() {
    check(
        "[output]\nwidth = 0\n",
        ErrorKind::OutOfRange,
        "output.width",
        "0\n",
        &["1..=16384", "`0`"],
    );
}

#[test]
fn height_too_large() {
    check(
        "[output]\nheight = 16385\n",
        ErrorKind::OutOfRange,
        "output.height",
        "16385",
        &["1..=16384"],
    );
}

#[test]
fn background_component_above_one() {
    check(
        "[output]\nbackground = [0, 0, 1.5, 1]\n",
        ErrorKind::OutOfRange,
        "output.background[2]",
        "1.5",
        &["0..=1", "`1.5`"],
    );
}

#[test]
fn spot_cutoff_between_90_and_180() {
    let e = check(
        "[[light]]\nid = 1\nspot_cutoff = 95\n",
        ErrorKind::OutOfRange,
        "light[0].spot_cutoff",
        "95",
        &["0..=90 or 180", "`95`"],
    );
    assert_eq!(e.column, 15);
}

#[test]
fn spot_exponent_above_128() {
    check(
        "[[light]]\nid = 1\nspot_exponent = 128.5\n",
        ErrorKind::OutOfRange,
        "light[0].spot_exponent",
        "128.5",
        &["0..=128"],
    );
}

#[test]
fn negative_attenuation() {
    check(
        "[[light]]\nid = 1\nlinear_attenuation = -0.1\n",
        ErrorKind::OutOfRange,
        "light[0].linear_attenuation",
        "-0.1",
        &[">= 0"],
    );
}

#[test]
fn negative_light_colour_component() {
    check(
        "[[light]]\nid = 1\ndiffuse = [1, -0.5, 1, 1]\n",
        ErrorKind::OutOfRange,
        "light[0].diffuse[1]",
        "-0.5",
        &[">= 0"],
    );
}

#[test]
fn light_position_all_zero() {
    check(
        "[[light]]\nid = 1\nposition = [0, 0, 0, 0]\n",
        ErrorKind::OutOfRange,
        "light[0].position",
        "[0, 0, 0, 0]",
        &["not all zero"],
    );
}

#[test]
fn spot_direction_all_zero() {
    check(
        "[[light]]\nid = 1\nspot_direction = [0, 0, 0]\n",
        ErrorKind::OutOfRange,
        "light[0].spot_direction",
        "[0, 0, 0]",
        &["not all zero"],
    );
}

#[test]
fn light_id_above_7() {
    check(
        "[[light]]\nid = 8\n",
        ErrorKind::OutOfRange,
        "light[0].id",
        "8",
        &["0..=7"],
    );
}

#[test]
fn material_shininess_above_128() {
    check(
        &format!("{SPHERE}material = {{ shininess = 200 }}\n"),
        ErrorKind::OutOfRange,
        "object[0].material.shininess",
        "200",
        &["0..=128"],
    );
}

#[test]
fn negative_back_material_emission() {
    check(
        &format!("{SPHERE}back_material = {{ emission = [0, 0, 0, -1] }}\n"),
        ErrorKind::OutOfRange,
        "object[0].back_material.emission[3]",
        "-1",
        &[">= 0"],
    );
}

#[test]
fn fovy_of_180() {
    check(
        "[camera]\nperspective = { fovy = 180 }\n",
        ErrorKind::OutOfRange,
        "camera.perspective.fovy",
        "180",
        &["0 < fovy < 180"],
    );
}

#[test]
fn perspective_near_zero() {
    check(
        "[camera]\nperspective = { near = 0, far = 10 }\n",
        ErrorKind::OutOfRange,
        "camera.perspective.near",
        "0,",
        &["near > 0"],
    );
}

#[test]
fn perspective_far_before_near() {
    check(
        "[camera]\nperspective = { near = 5, far = 2 }\n",
        ErrorKind::OutOfRange,
        "camera.perspective.far",
        "2 }",
        &["far > near"],
    );
}

#[test]
fn perspective_near_beyond_the_default_far() {
    check(
        "[camera]\nperspective = { near = 500 }\n",
        ErrorKind::OutOfRange,
        "camera.perspective.near",
        "500",
        &["near < far"],
    );
}

#[test]
fn ortho_left_equals_right() {
    check(
        "[camera]\northo = { left = 2, right = 2.0, bottom = -1, top = 1, near = 1, far = 5 }\n",
        ErrorKind::OutOfRange,
        "camera.ortho.right",
        "2.0",
        &["right != left"],
    );
}

#[test]
fn ortho_near_equals_far() {
    check(
        "[camera]\northo = { left = -1, right = 1, bottom = -1, top = 1, near = 3, far = 3.0 }\n",
        ErrorKind::OutOfRange,
        "camera.ortho.far",
        "3.0",
        &["far != near"],
    );
}

#[test]
fn frustum_bottom_equals_top() {
    check(
        "[camera]\nfrustum = { left = -1, right = 1, bottom = 0.5, top = 0.50, near = 1, far = 5 }\n",
        ErrorKind::OutOfRange,
        "camera.frustum.top",
        "0.50",
        &["top != bottom"],
    );
}

#[test]
fn frustum_negative_near() {
    check(
        "[camera]\nfrustum = { left = -1, right = 1, bottom = -1, top = 1, near = -1, far = 5 }\n",
        ErrorKind::OutOfRange,
        "camera.frustum.near",
        "-1, far",
        &["near > 0"],
    );
}

#[test]
fn ortho_missing_a_plane() {
    check(
        "[camera]\northo = { left = -1, right = 1, bottom = -1, near = 1, far = 5 }\n",
        ErrorKind::MissingField,
        "camera.ortho.top",
        "{ left",
        &["missing field `top`"],
    );
}

#[test]
fn rotate_about_a_zero_axis() {
    check(
        &format!(
            "{SPHERE}transform = [\n  {{ translate = [0, 1, 0] }},\n  {{ rotate = {{ angle = 30, axis = [0, 0, 0] }} }},\n]\n"
        ),
        ErrorKind::OutOfRange,
        "object[0].transform[1].rotate.axis",
        "[0, 0, 0]",
        &["not zero"],
    );
}

#[test]
fn rotate_without_an_angle() {
    check(
        &format!("{SPHERE}transform = [{{ rotate = {{ axis = [0, 1, 0] }} }}]\n"),
        ErrorKind::MissingField,
        "object[0].transform[0].rotate.angle",
        "{ axis",
        &["missing field `angle`"],
    );
}

#[test]
fn transform_step_with_two_keys() {
    check(
        &format!("{SPHERE}transform = [{{ translate = [1, 0, 0], scale = 2 }}]\n"),
        ErrorKind::Conflict,
        "object[0].transform[0].scale",
        "scale",
        &["exactly one key", "translate"],
    );
}

#[test]
fn empty_transform_step() {
    check(
        &format!("{SPHERE}transform = [{{}}]\n"),
        ErrorKind::MissingField,
        "object[0].transform[0]",
        "{}",
        &["exactly one of"],
    );
}

#[test]
fn shadow_plane_without_a_normal() {
    check(
        "[[object]]\nname = \"floor\"\nmesh = { shape = \"plane\" }\n[[light]]\nid = 0\n[[shadow]]\nreceiver = \"floor\"\nlight = 0\nplane = [0, 0, 0, 1]\n",
        ErrorKind::OutOfRange,
        "shadow[0].plane",
        "[0, 0, 0, 1]",
        &["(a, b, c) is not all zero"],
    );
}

// --- Unknown words ---

#[test]
fn unknown_shape_name() {
    check(
        "[[object]]\nmesh = { shape = \"sphre\" }\n",
        ErrorKind::UnknownValue,
        "object[0].mesh.shape",
        "\"sphre\"",
        &["did you mean \"sphere\"?"],
    );
}

#[test]
fn unknown_shading() {
    check(
        &format!("{SPHERE}shading = \"gouraud\"\n"),
        ErrorKind::UnknownValue,
        "object[0].shading",
        "\"gouraud\"",
        &["\"flat\", \"smooth\", \"phong\""],
    );
}

#[test]
fn unknown_color_material_mode() {
    check(
        &format!("{SPHERE}color_material = \"ambient_diffuse\"\n"),
        ErrorKind::UnknownValue,
        "object[0].color_material",
        "\"ambient_diffuse\"",
        &["ambient_and_diffuse"],
    );
}

// --- Shape parameters ---

#[test]
fn sphere_with_two_slices() {
    check(
        "[[object]]\nmesh = { shape = \"sphere\", slices = 2 }\n",
        ErrorKind::OutOfRange,
        "object[0].mesh.slices",
        "2 }",
        &["3..=1024"],
    );
}

#[test]
fn teapot_with_absurd_subdivisions() {
    check(
        "[[object]]\nmesh = { shape = \"teapot\", subdivisions = 100000 }\n",
        ErrorKind::OutOfRange,
        "object[0].mesh.subdivisions",
        "100000",
        &["1..=128"],
    );
}

#[test]
fn torus_with_zero_tube() {
    check(
        "[[object]]\nmesh = { shape = \"torus\", inner = 0 }\n",
        ErrorKind::OutOfRange,
        "object[0].mesh.inner",
        "0 }",
        &["> 0"],
    );
}

#[test]
fn plane_with_negative_size() {
    check(
        "[[object]]\nmesh = { shape = \"plane\", size = -3 }\n",
        ErrorKind::OutOfRange,
        "object[0].mesh.size",
        "-3",
        &["> 0"],
    );
}

#[test]
fn cube_with_infinite_size() {
    check(
        "[[object]]\nmesh = { shape = \"cube\", size = inf }\n",
        ErrorKind::NotFinite,
        "object[0].mesh.size",
        "inf",
        &["finite"],
    );
}

#[test]
fn plane_with_float_divisions() {
    check(
        "[[object]]\nmesh = { shape = \"plane\", divisions = 2.5 }\n",
        ErrorKind::WrongType,
        "object[0].mesh.divisions",
        "2.5",
        &["an integer"],
    );
}

// --- Missing and conflicting fields ---

#[test]
fn object_without_a_mesh() {
    check(
        "[output]\nwidth = 3\n\n[[object]]\nname = \"a\"\n",
        ErrorKind::MissingField,
        "object[0].mesh",
        "[[object]]",
        &["missing field `mesh`"],
    );
}

#[test]
fn light_without_an_id() {
    check(
        "[[light]]\nspot_cutoff = 10\n",
        ErrorKind::MissingField,
        "light[0].id",
        "[[light]]",
        &["missing field `id`"],
    );
}

#[test]
fn mesh_with_both_obj_and_shape() {
    check(
        "[[object]]\nmesh = { obj = \"a.obj\", shape = \"cube\" }\n",
        ErrorKind::Conflict,
        "object[0].mesh.shape",
        "\"cube\"",
        &["either"],
    );
}

#[test]
fn two_projections() {
    check(
        "[camera]\nperspective = { fovy = 30 }\northo = { left = -1, right = 1, bottom = -1, top = 1, near = 1, far = 2 }\n",
        ErrorKind::Conflict,
        "camera.ortho",
        "ortho",
        &["only one of", "line 2"],
    );
}

#[test]
fn eye_equals_center() {
    check(
        "[camera]\neye = [1, 2, 3]\ncenter = [1, 2, 3.0]\n",
        ErrorKind::Conflict,
        "camera.center",
        "[1, 2, 3.0]",
        &["must differ"],
    );
}

#[test]
fn default_center_equals_given_eye() {
    check(
        "[camera]\neye = [0, 0, -1]\n",
        ErrorKind::Conflict,
        "camera.eye",
        "[0, 0, -1]",
        &["must differ"],
    );
}

#[test]
fn up_parallel_to_the_view_direction() {
    check(
        "[camera]\neye = [0, 5, 0]\ncenter = [0, 0, 0]\n",
        ErrorKind::Conflict,
        "camera.center",
        "[0, 0, 0]",
        &["parallel"],
    );
    check(
        "[camera]\neye = [0, 5, 0]\nup = [0, -2, 0]\ncenter = [0, 0, 0]\n",
        ErrorKind::Conflict,
        "camera.up",
        "[0, -2, 0]",
        &["parallel"],
    );
}

#[test]
fn zero_up() {
    check(
        "[camera]\nup = [0, 0, 0]\n",
        ErrorKind::Conflict,
        "camera.up",
        "[0, 0, 0]",
        &["zero or parallel"],
    );
}

// --- Duplicates ---

#[test]
fn duplicate_object_names() {
    let e = check(
        "[[object]]\nname = \"pot\"\nmesh = { shape = \"teapot\" }\n\n[[object]]\nname = \"pot\"\nmesh = { shape = \"cube\" }\n",
        ErrorKind::Duplicate,
        "object[1].name",
        "\"pot\"\nmesh = { shape = \"cube\"",
        &["object[0] (line 2)"],
    );
    assert_eq!((e.line, e.column), (6, 8));
}

#[test]
fn duplicate_light_ids() {
    check(
        "[[light]]\nid = 3\n[[light]]\nid = 0x3\n",
        ErrorKind::Duplicate,
        "light[1].id",
        "0x3",
        &["already used by light[0]"],
    );
}

#[test]
fn duplicate_caster() {
    check(
        "[[object]]\nname = \"a\"\nmesh = { shape = \"cube\" }\n[[object]]\nname = \"b\"\nmesh = { shape = \"cube\" }\n[[light]]\nid = 0\n[[shadow]]\nreceiver = \"a\"\nlight = 0\ncasters = [\"b\", \"b\" ]\n",
        ErrorKind::Duplicate,
        "shadow[0].casters[1]",
        "\"b\" ]",
        &["already listed"],
    );
}

// --- References to nothing ---

const TWO_OBJECTS: &str = "[[object]]\nname = \"floor\"\nmesh = { shape = \"plane\" }\n[[object]]\nname = \"teapot\"\nmesh = { shape = \"teapot\" }\n";

#[test]
fn light_frame_naming_no_object() {
    check(
        &format!("{TWO_OBJECTS}[[light]]\nid = 0\nframe = \"tepot\"\n"),
        ErrorKind::UnknownReference,
        "light[0].frame",
        "\"tepot\"",
        &[
            "no object is named \"tepot\"",
            "did you mean \"teapot\"?",
            "\"eye\", \"world\", \"floor\", \"teapot\"",
        ],
    );
}

#[test]
fn shadow_receiver_naming_no_object() {
    check(
        &format!("{TWO_OBJECTS}[[light]]\nid = 0\n[[shadow]]\nreceiver = \"ground\"\nlight = 0\n"),
        ErrorKind::UnknownReference,
        "shadow[0].receiver",
        "\"ground\"",
        &["\"ground\""],
    );
}

#[test]
fn shadow_caster_naming_no_object() {
    check(
        &format!(
            "{TWO_OBJECTS}[[light]]\nid = 0\n[[shadow]]\nreceiver = \"floor\"\nlight = 0\ncasters = [\"teapot\", \"cup\"]\n"
        ),
        ErrorKind::UnknownReference,
        "shadow[0].casters[1]",
        "\"cup\"",
        &["\"cup\""],
    );
}

#[test]
fn shadow_light_that_does_not_exist() {
    check(
        &format!(
            "{TWO_OBJECTS}[[light]]\nid = 0\n[[light]]\nid = 4\n[[shadow]]\nreceiver = \"floor\"\nlight = 1\n"
        ),
        ErrorKind::UnknownReference,
        "shadow[0].light",
        "1\n",
        &["no [[light]] has id 1", "0, 4"],
    );
}

#[test]
fn shadow_without_a_receiver() {
    check(
        &format!("{TWO_OBJECTS}[[light]]\nid = 0\n[[shadow]]\nlight = 0\n"),
        ErrorKind::MissingField,
        "shadow[0].receiver",
        "[[shadow]]",
        &["missing"],
    );
}

// --- Meshes that cannot be read ---

fn data(name: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
}

#[test]
fn missing_obj_file() {
    let path = data("missing_obj.toml");
    let e = load(&path).unwrap_err();
    assert_eq!(e.kind, ErrorKind::Mesh);
    assert_eq!(
        (e.line, e.column, e.field.as_str()),
        (2, 16, "object[0].mesh.obj")
    );
    assert!(
        e.message.starts_with(&format!(
            "{}:2:16: object[0].mesh.obj: cannot read OBJ file ",
            path.display()
        )),
        "{}",
        e.message
    );
    assert!(
        e.message
            .contains(&data("models/nowhere.obj").display().to_string()),
        "{}",
        e.message
    );
}

#[test]
fn obj_file_with_a_bad_face_names_its_line() {
    let path = data("bad_obj.toml");
    let e = load(&path).unwrap_err();
    assert_eq!(e.kind, ErrorKind::Mesh);
    assert_eq!(
        (e.line, e.column, e.field.as_str()),
        (3, 16, "object[0].mesh.obj")
    );
    // The OBJ file and the line of the bad face (`f 1 2 9` is line 5).
    let obj = format!("{}:5: ", data("bad_index.obj").display());
    assert!(e.reason.contains(&obj), "{}", e.message);
}

#[test]
fn empty_obj_path() {
    check(
        "[[object]]\nmesh = { obj = \"\" }\n",
        ErrorKind::OutOfRange,
        "object[0].mesh.obj",
        "\"\"",
        &["OBJ file"],
    );
}

#[test]
fn missing_scene_file() {
    let e = load(Path::new("cases/no_such_scene.toml")).unwrap_err();
    assert_eq!(e.kind, ErrorKind::Io);
    assert!(
        e.message
            .starts_with("cases/no_such_scene.toml: cannot read the scene file"),
        "{}",
        e.message
    );
}

#[test]
fn the_diagnostic_underlines_the_value() {
    use miette::Diagnostic;
    let e = parse("[[light]]\nid = 1\nspot_cutoff = 95\n", Path::new(FILE)).unwrap_err();
    let labels: Vec<_> = e.labels().unwrap().collect();
    assert_eq!(labels.len(), 1);
    // The report's source is a window of the offending line: the label is 14 characters
    // into it, and the window says where it is in the file (0-based line 2, column 14).
    assert_eq!((labels[0].offset(), labels[0].len()), (14, 2));
    let source = e.source_code().unwrap();
    let at = source.read_span(labels[0].inner(), 0, 0).unwrap();
    assert_eq!((at.line(), at.column()), (2, 14));
}
