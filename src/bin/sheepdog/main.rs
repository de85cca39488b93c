//! `sheepdog`: the native command line over the `sheepdog` crate.
//!
//! Every subcommand validates its input and reports a bad flag, file or JSON document as one line on stderr with
//! exit code 2 (clap's own usage errors also exit with 2); it never prints a panic trace for bad input. A reader
//! that closes stdout (or a pipe given as an output file) early ends the subcommand quietly with exit code 0.

#[cfg(not(target_arch = "wasm32"))]
mod cli;
#[cfg(not(target_arch = "wasm32"))]
mod io;
#[cfg(not(target_arch = "wasm32"))]
mod route;
#[cfg(not(target_arch = "wasm32"))]
mod simulate;
#[cfg(not(target_arch = "wasm32"))]
mod sweep;

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    std::process::exit(cli::main());
}

#[cfg(target_arch = "wasm32")]
fn main() {}
