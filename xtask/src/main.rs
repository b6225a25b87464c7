//! `cargo xtask fmu`: build the release cdylib and package target/fmu/GearTrain.fmu.
fn main() {
    eprintln!("xtask: no task implemented yet");
    std::process::exit(2);
}
