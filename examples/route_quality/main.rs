//! The route-quality study: how close each solver comes to the optimal guidance cost W(π) (eqs. 17–18) on
//! settled flocks, and how often the default two-opt reaches it.
//!
//! ```sh
//! cargo run --release --example route_quality -- --placements 200
//! ```
//!
//! For each N (`--sizes`, default 10, 20, 50): settled placements (`sim::placement::place`, eq. 27 and 50
//! settling steps) at ρ = 0.001 with seeds `--first-seed`.. (`--placements` of them, default 50). The
//! reference W is Held–Karp for N ≤ 20; for larger N it is the best of 8 two-opt runs of 5 000 restarts,
//! certified optimal by the branch and bound of [`certify`] where it finishes within 100 000 nodes
//! (`--verbose` prints its per-instance statistics). Printed, as Markdown:
//! * W_RLS / W_ref after 10 000 RLS iterations (mean and 95th percentile) for Reverse, Jump and Exchange;
//! * how many instances two-opt with 100, 1 000 and the default 2 000 restarts solves to the reference;
//! * on the paper's example setting (N = 20, ρ = 0.0012) the mean W of the initial route, of each operator and
//!   of the optimum, beside the paper's single example (eqs. 28–31).
//!
//! Every number is a function of the seeds; timings are criterion's (`cargo bench --bench route`).

use clap::Parser;
use sheepdog::params::Params;
use sheepdog::rng::derive_seed;
use sheepdog::route::{held_karp, plan, Operator, RouteProblem, Solver, DEFAULT_RESTARTS};
use sheepdog::sim::placement::place;

mod certify;

/// The most sheep Held–Karp is used for as the reference (above, two-opt with a certificate).
const HELD_KARP_UP_TO: usize = 20;
/// The branch-and-bound node limit of a certificate.
const CERTIFY_NODES: usize = 100_000;

/// How close RLS and two-opt come to the optimal route on settled flocks.
#[derive(Debug, Parser)]
struct Args {
    /// Placements per N (seeds first-seed ..).
    #[arg(long, default_value_t = 50)]
    placements: u64,
    /// The first seed.
    #[arg(long, default_value_t = 0)]
    first_seed: u64,
    /// The flock sizes N (comma-separated).
    #[arg(long, value_delimiter = ',', default_value = "10,20,50")]
    sizes: Vec<usize>,
    /// Print the branch-and-bound statistics of every certified instance.
    #[arg(long)]
    verbose: bool,
}

/// The mean and the 95th percentile of `v`.
fn mean_p95(mut v: Vec<f64>) -> (f64, f64) {
    v.sort_by(f64::total_cmp);
    let mean = v.iter().sum::<f64>() / v.len() as f64;
    let p95 = v[((v.len() as f64 * 0.95).ceil() as usize).min(v.len()) - 1];
    (mean, p95)
}

/// The route problem of the settled placement of `n` sheep at density `rho` with `seed`.
fn settled_problem(n: usize, rho: f64, seed: u64) -> RouteProblem {
    let params = Params::with_flock(n, rho);
    let flock = place(&params, seed).expect("the study's parameters are valid");
    RouteProblem::for_flock(&params, &flock).expect("a settled flock is a valid route problem")
}

/// The reference W of `p` above [`HELD_KARP_UP_TO`]: the best of 8 long two-opt runs, and its certificate.
fn certified_reference(p: &RouteProblem, seed: u64) -> (f64, certify::Certificate) {
    let best = (0..8)
        .map(|k| {
            plan(
                p,
                &Solver::TwoOpt { restarts: 5000 },
                derive_seed(seed, &[k, 99]),
            )
            .expect("two-opt plans any N")
            .cost
        })
        .fold(f64::INFINITY, f64::min);
    (best, certify::optimum(p, best, CERTIFY_NODES))
}

fn main() {
    let args = Args::parse();
    if args.placements == 0 || args.sizes.is_empty() {
        eprintln!("route_quality: --placements and --sizes must not be empty");
        std::process::exit(2);
    }
    let (placements, first) = (args.placements, args.first_seed);
    let ops = [Operator::Reverse, Operator::Jump, Operator::Exchange];
    let two_opt = [100u32, 1000, DEFAULT_RESTARTS];
    println!(
        "W / W_ref after 10 000 RLS iterations, {placements} settled placements at rho = 0.001 (seeds {first}..)"
    );
    println!(
        "| N | reference | Reverse mean / p95 | Jump mean / p95 | Exchange mean / p95 | two-opt at ref: {} |",
        two_opt.map(|r| format!("{r} restarts")).join(", ")
    );
    for &n in &args.sizes {
        let mut ratios = vec![Vec::new(); ops.len()];
        let mut hits = [0usize; 3];
        let (mut certified, mut bnb_nodes) = (0, 0);
        for seed in first..first + placements {
            let p = settled_problem(n, 0.001, seed);
            let reference = if n <= HELD_KARP_UP_TO {
                held_karp(&p).expect("N is within Held–Karp's limit").1
            } else {
                let (best, cert) = certified_reference(&p, seed);
                bnb_nodes += cert.nodes;
                if args.verbose {
                    println!(
                        "seed {seed}: {} B&B nodes, root bound {} vs {best} (gap {:.4} %)",
                        cert.nodes,
                        cert.root_bound,
                        100.0 * (best - cert.root_bound) / best
                    );
                }
                match cert.optimum {
                    Some(opt) if opt >= best * (1.0 - 1e-9) => certified += 1,
                    Some(opt) => {
                        panic!(
                            "seed {seed}: branch and bound found {opt} below the reference {best}"
                        )
                    }
                    None => println!("seed {seed}: not certified within {CERTIFY_NODES} nodes"),
                }
                best
            };
            for (k, &op) in ops.iter().enumerate() {
                let w = plan(&p, &Solver::paper(op), seed)
                    .expect("RLS plans any N")
                    .cost;
                ratios[k].push(w / reference);
            }
            for (k, &restarts) in two_opt.iter().enumerate() {
                let w = plan(&p, &Solver::TwoOpt { restarts }, seed)
                    .expect("two-opt plans any N")
                    .cost;
                assert!(
                    w >= reference * (1.0 - 1e-9),
                    "N = {n}, seed {seed}: {w} below the reference {reference}"
                );
                hits[k] += usize::from(w <= reference * (1.0 + 1e-9));
            }
        }
        let s: Vec<(f64, f64)> = ratios.into_iter().map(mean_p95).collect();
        let reference = if n <= HELD_KARP_UP_TO {
            "Held–Karp".to_string()
        } else {
            format!(
                "best of 8 x two-opt(5000), {certified}/{placements} certified ({bnb_nodes} B&B nodes)"
            )
        };
        println!(
            "| {n} | {reference} | {:.3} / {:.3} | {:.3} / {:.3} | {:.3} / {:.3} | {} |",
            s[0].0,
            s[0].1,
            s[1].0,
            s[1].1,
            s[2].0,
            s[2].1,
            hits.map(|h| format!("{h}/{placements}")).join(", ")
        );
    }

    println!(
        "\nThe paper's example setting, N = 20, rho = 0.0012 (paper: initial 1619, Reverse 459, Jump 532, \
         Exchange 739):"
    );
    let mut sums = [0.0; 5];
    for seed in 0..placements {
        let p = settled_problem(20, 0.0012, seed);
        let plans: Vec<_> = ops
            .iter()
            .map(|&op| plan(&p, &Solver::paper(op), seed).expect("RLS plans any N"))
            .collect();
        sums[0] += plans[0].initial_cost;
        for (k, pl) in plans.iter().enumerate() {
            sums[k + 1] += pl.cost;
        }
        sums[4] += held_karp(&p).expect("N = 20 is within Held–Karp's limit").1;
    }
    let m = sums.map(|s| s / placements as f64);
    println!(
        "mean over {placements}: initial {:.1}, Reverse {:.1}, Jump {:.1}, Exchange {:.1}, optimum {:.1}",
        m[0], m[1], m[2], m[3], m[4]
    );
}
