//! Every `Gl` call's error cases on Mesa, through both backends: the table of
//! `illume_mesa::programs::error_cases`, each answer the one GL's specification gives
//! except the cases the table marks as Mesa's deviations.

use illume_gl::*;
use illume_mesa::programs::{error_cases, run_error_cases};
use illume_mesa::{Backend, MesaGl};

fn check(backend: Backend) {
    let mut gl = MesaGl::with_backend(16, 16, backend).expect("Mesa loads here");
    let answers = run_error_cases(&mut gl);
    let cases = error_cases();
    assert_eq!(answers.len(), cases.len());
    let mut wrong = Vec::new();
    for (case, answer) in cases.iter().zip(&answers) {
        if answer.first != case.mesa || answer.second != NO_ERROR {
            wrong.push(format!(
                "{}: expected 0x{:04X}, got 0x{:04X} then 0x{:04X}",
                case.name, case.mesa, answer.first, answer.second
            ));
        }
    }
    assert!(wrong.is_empty(), "{backend}:\n{}", wrong.join("\n"));
    // The table leaves GL as it found it: depth 1, no error, outside begin/end.
    let mut depth = [0];
    gl.get_integerv(MODELVIEW_STACK_DEPTH, &mut depth);
    assert_eq!((depth[0], gl.get_error()), (1, NO_ERROR));
}

#[test]
fn every_error_case_gives_gls_error_through_osmesa() {
    check(Backend::OsMesa);
}

#[test]
fn every_error_case_gives_gls_error_through_egl() {
    check(Backend::Egl);
}

#[test]
fn the_table_marks_few_deviations_and_covers_every_error_code() {
    let cases = error_cases();
    let deviations: Vec<_> = cases
        .iter()
        .filter(|c| c.mesa != c.expected)
        .map(|c| c.name)
        .collect();
    assert!(deviations.len() <= 3, "{deviations:?}");
    for code in [
        NO_ERROR,
        INVALID_ENUM,
        INVALID_VALUE,
        INVALID_OPERATION,
        STACK_OVERFLOW,
        STACK_UNDERFLOW,
    ] {
        assert!(
            cases.iter().filter(|c| c.expected == code).count() >= 2,
            "0x{code:04X}"
        );
    }
}

/// The same table on illume's own context: every answer is the specification's (where
/// Mesa deviates, `expected` is still GL's, and illume follows GL).
#[test]
fn every_error_case_gives_gls_error_on_illumes_context() {
    let mut gl = Context::new(16, 16);
    let answers = run_error_cases(&mut gl);
    let cases = error_cases();
    assert_eq!(answers.len(), cases.len());
    let wrong: Vec<String> = cases
        .iter()
        .zip(&answers)
        .filter(|(case, answer)| answer.first != case.expected || answer.second != NO_ERROR)
        .map(|(case, answer)| {
            format!(
                "{}: expected 0x{:04X}, got 0x{:04X} then 0x{:04X}",
                case.name, case.expected, answer.first, answer.second
            )
        })
        .collect();
    assert!(wrong.is_empty(), "illume's Context:\n{}", wrong.join("\n"));
    let mut depth = [0];
    gl.get_integerv(MODELVIEW_STACK_DEPTH, &mut depth);
    assert_eq!((depth[0], gl.get_error()), (1, NO_ERROR));
}
