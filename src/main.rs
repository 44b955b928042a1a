//! The `hmdposer` command line: replay, kinematics and (later) serve and client.
fn main() {
    println!("hmdposer: subcommands arrive with the inference core");
}
