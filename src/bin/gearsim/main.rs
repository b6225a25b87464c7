//! `gearsim`: the command-line front end of the GearTrain library.
fn main() {
    eprintln!("gearsim: no command implemented yet");
    std::process::exit(2);
}
