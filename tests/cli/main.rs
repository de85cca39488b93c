//! The `sheepdog` command line: output schemas, the `step` cross-check contract, and clean errors.
//!
//! One test target in modules: `run` (simulate, placement, step and compare), `errors` (bad flags, choices,
//! help and malformed input), `sweep` (sweep, merge, report and pipes); the helpers they share are here.
#![cfg(not(target_arch = "wasm32"))]

use glam::DVec2;
use serde_json::Value;
use sheepdog::params::Params;
use sheepdog::route::{held_karp, RouteProblem};
use sheepdog::sim::terms::{DogTerm, SheepTerm};
use sheepdog::{Choice, StepTerms, World};

#[path = "../common/cli.rs"]
mod cli;
use cli::{assert_clean_error, json_of, sheepdog, sheepdog_head};

mod dogs;
mod errors;
mod run;
mod split;
mod sweep;

/// The keys of a JSON object, sorted.
fn keys(v: &Value) -> Vec<&str> {
    let mut k: Vec<&str> = v
        .as_object()
        .expect("a JSON object")
        .keys()
        .map(String::as_str)
        .collect();
    k.sort_unstable();
    k
}

/// The f64 pair `[x, y]` of a JSON array.
fn vec2(v: &Value) -> DVec2 {
    let a = v.as_array().expect("[x, y]");
    assert_eq!(a.len(), 2);
    DVec2::new(a[0].as_f64().unwrap(), a[1].as_f64().unwrap())
}

/// The `[[x, y], …]` of a JSON array.
fn vec2s(v: &Value) -> Vec<DVec2> {
    v.as_array().expect("an array").iter().map(vec2).collect()
}

fn bits(v: &[DVec2]) -> Vec<[u64; 2]> {
    v.iter().map(|p| p.to_array().map(f64::to_bits)).collect()
}

/// A temporary directory for one test, removed when dropped.
struct TempDir(std::path::PathBuf);

impl TempDir {
    fn new(name: &str) -> Self {
        let dir = std::env::temp_dir().join(format!("sheepdog-cli-{name}-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        TempDir(dir)
    }

    /// `name` inside the directory, written with `text`.
    fn file(&self, name: &str, text: &[u8]) -> String {
        let path = self.0.join(name);
        std::fs::write(&path, text).unwrap();
        self.path(name)
    }

    /// `name` inside the directory, as an argument.
    fn path(&self, name: &str) -> String {
        self.0.join(name).to_str().unwrap().to_string()
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// The first lines a normal run of each subcommand prints to stderr (sweep's summary of what it will run).
fn is_usual_note(line: &str) -> bool {
    line.starts_with("sweep: model ")
}
