//! illume's developer tasks (`cargo xtask <task>`).

fn main() {
    eprintln!("usage: cargo xtask <render|mesa|bless>");
    std::process::exit(2);
}
