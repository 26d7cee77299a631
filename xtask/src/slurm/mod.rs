//! `cargo xtask slurm-e2e`: docs/campaigns.md's Slurm array-job recipe on
//! a real one-node cluster started here.
//!
//! The steps: install `slurm-wlm` and `munge` from Debian's packages where
//! missing ([`ensure_packages`]); build `liftsim`; start `munged`,
//! `slurmctld` and `slurmd` in a fresh work directory ([`cluster`]);
//! write the recipe's script and submission from docs/campaigns.md
//! ([`recipe`]); submit it on a small real campaign, kill one array task
//! part-way, check that the merge reports it missing, resubmit that
//! index, merge again, and compare the merged tables byte for byte with a
//! single-machine `liftsim sweep`. The daemons are stopped by their
//! process ids when [`cluster::Cluster`] drops, also on failure.

pub mod cluster;
pub mod recipe;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use crate::{Error, Result};

use cluster::{Cluster, run_checked};

/// Options of `slurm-e2e`.
#[derive(Debug, Clone, clap::Args)]
pub struct SlurmArgs {
    /// Work directory [default: a fresh temporary directory].
    #[arg(long)]
    pub work: Option<PathBuf>,
    /// Keep the work directory.
    #[arg(long)]
    pub keep: bool,
}

/// Array tasks (shards) of the test campaign.
const TASKS: usize = 4;
/// The array task that is killed part-way.
const KILLED: usize = 2;

/// The test campaign: 2 modes x 3 Hs x 2 Tp x 2 seeds = 24 runs of the
/// thesis lowering (120 s each, about 0.7 s of CPU), 6 per shard.
fn campaign_text(base: &Path) -> String {
    format!(
        r#"name = "slurm-e2e"
base_scenario = "{}"
seed = 5
seeds = 2
baseline_mode = "none"

[set]
"sea.kind" = "jonswap"

[paths]
period_as = "wp_rad_s"

[axes]
control_mode = ["none", "heave"]
hs_m = [1.5, 3.0, 4.5]
tp_s = [7.0, 10.0]

[criteria]
no_slack = true
max_tension_n = 400000.0
"#,
        base.display()
    )
}

/// The outputs that must be bitwise equal to a single-machine sweep.
const COMPARED: [&str; 3] = ["cases.csv", "stats.csv", "operability.csv"];

/// Which packages provide the programs the test needs.
const PROGRAMS: [(&str, &str); 5] = [
    ("munged", "munge"),
    ("slurmctld", "slurmctld"),
    ("slurmd", "slurmd"),
    ("sbatch", "slurm-client"),
    ("scancel", "slurm-client"),
];

fn on_path(program: &str) -> bool {
    let dirs = std::env::var_os("PATH").unwrap_or_default();
    std::env::split_paths(&dirs)
        .chain(["/usr/sbin", "/sbin"].map(PathBuf::from))
        .any(|d| d.join(program).is_file())
}

/// Installs `slurm-wlm` and `munge` with apt-get when a program is
/// missing: as root directly, else through `sudo -n`. Returns the
/// packages installed.
pub fn ensure_packages() -> Result<Vec<&'static str>> {
    let missing: Vec<&str> = PROGRAMS
        .iter()
        .filter(|(p, _)| !on_path(p))
        .map(|(_, pkg)| *pkg)
        .collect();
    if missing.is_empty() {
        return Ok(Vec::new());
    }
    let root = Command::new("id")
        .arg("-u")
        .output()
        .is_ok_and(|o| String::from_utf8_lossy(&o.stdout).trim() == "0");
    let sudo = !root
        && Command::new("sudo")
            .args(["-n", "true"])
            .status()
            .is_ok_and(|s| s.success());
    if !root && !sudo {
        return Err(Error::slurm(
            "install",
            format!(
                "missing {}; install slurm-wlm and munge (apt-get install slurm-wlm munge) \
                 or run as root or with passwordless sudo",
                missing.join(", ")
            ),
        ));
    }
    let packages = ["slurm-wlm", "munge"];
    for args in [
        vec!["apt-get", "update", "-q"],
        vec!["apt-get", "install", "-y", "-q", "--no-install-recommends"]
            .into_iter()
            .chain(packages)
            .collect(),
    ] {
        let mut cmd = if sudo {
            let mut c = Command::new("sudo");
            c.arg("-n").args(&args);
            c
        } else {
            let mut c = Command::new(args[0]);
            c.args(&args[1..]);
            c
        };
        cmd.env("DEBIAN_FRONTEND", "noninteractive");
        run_checked("install", &mut cmd)?;
    }
    Ok(packages.to_vec())
}

/// The cargo target directory of the workspace.
fn target_dir(root: &Path) -> Result<PathBuf> {
    let meta = cargo_metadata::MetadataCommand::new()
        .manifest_path(root.join("Cargo.toml"))
        .no_deps()
        .exec()
        .map_err(|e| Error::slurm("build", format!("cargo metadata: {e}")))?;
    Ok(meta.target_directory.into_std_path_buf())
}

/// Builds `liftsim` in release and returns its path.
fn build_liftsim(root: &Path) -> Result<PathBuf> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    run_checked(
        "build",
        Command::new(cargo)
            .args(["build", "--release", "--locked", "-p", "liftsim"])
            .current_dir(root),
    )?;
    let exe = target_dir(root)?.join("release").join("liftsim");
    if exe.is_file() {
        Ok(exe)
    } else {
        Err(Error::slurm("build", format!("no {}", exe.display())))
    }
}

/// Count of case-seed records in a shard's output directory.
fn records(dir: &Path) -> usize {
    std::fs::read_dir(dir.join("cases")).map_or(0, |rd| {
        rd.filter_map(std::result::Result::ok)
            .filter(|e| e.file_name().to_string_lossy().ends_with(".json"))
            .count()
    })
}

/// The records of a shard with their modification times.
fn record_times(dir: &Path) -> Vec<(PathBuf, std::time::SystemTime)> {
    let mut v: Vec<_> = std::fs::read_dir(dir.join("cases"))
        .map(|rd| {
            rd.filter_map(std::result::Result::ok)
                .filter(|e| e.file_name().to_string_lossy().ends_with(".json"))
                .filter_map(|e| Some((e.path(), e.metadata().ok()?.modified().ok()?)))
                .collect()
        })
        .unwrap_or_default();
    v.sort();
    v
}

/// Runs the whole test; returns its report (steps with their times).
pub fn run(args: &SlurmArgs) -> Result<String> {
    let start = Instant::now();
    let mut report = Vec::new();
    let installed = ensure_packages()?;
    report.push(if installed.is_empty() {
        "packages: slurm and munge already installed".to_owned()
    } else {
        format!("packages: installed {}", installed.join(", "))
    });
    let root = crate::validate::workspace_root();
    let liftsim = build_liftsim(&root)?;
    report.push(format!(
        "built {} ({:.1} s)",
        liftsim.display(),
        start.elapsed().as_secs_f64()
    ));

    let (work, tmp) = match &args.work {
        Some(w) => {
            std::fs::create_dir_all(w).map_err(|e| Error::io(w, e))?;
            (w.canonicalize().map_err(|e| Error::io(w, e))?, None)
        }
        None => {
            let t = tempfile::Builder::new()
                .prefix("liftsim-slurm-e2e-")
                .tempdir()
                .map_err(|e| Error::io(std::env::temp_dir(), e))?;
            (t.path().to_owned(), Some(t))
        }
    };
    let result = run_in(&work, &root, &liftsim, &mut report);
    if let Some(t) = tmp
        && (args.keep || result.is_err())
    {
        // Not removed: the logs are there to look at.
        let _ = t.keep();
    }
    if args.keep || result.is_err() {
        report.push(format!("work directory: {}", work.display()));
    }
    match result {
        Ok(()) => {
            report.push(format!(
                "slurm-e2e passed in {:.1} s",
                start.elapsed().as_secs_f64()
            ));
            Ok(report.join("\n"))
        }
        Err(e) => {
            eprintln!("{}", report.join("\n"));
            Err(e)
        }
    }
}

fn run_in(work: &Path, root: &Path, liftsim: &Path, report: &mut Vec<String>) -> Result<()> {
    let t0 = Instant::now();
    let doc_path = root.join("docs/campaigns.md");
    let doc = std::fs::read_to_string(&doc_path).map_err(|e| Error::io(&doc_path, e))?;
    let recipe = recipe::Recipe::from_doc(&doc)?;

    let base = root.join("data/scenarios/thesis-ss5.toml");
    let campaign = work.join("campaign.toml");
    std::fs::write(&campaign, campaign_text(&base)).map_err(|e| Error::io(&campaign, e))?;
    let script = work.join("sweep-array.sh");
    std::fs::write(&script, &recipe.script).map_err(|e| Error::io(&script, e))?;
    std::fs::create_dir_all(work.join("logs")).map_err(|e| Error::io(work, e))?;

    let cluster = Cluster::start(&work.join("cluster"))?;
    report.push(format!(
        "cluster up: munged, slurmctld, slurmd (pids {:?}), node {} with 2 CPUs ({:.1} s)",
        cluster.pids(),
        cluster.node,
        t0.elapsed().as_secs_f64()
    ));
    let runs = work.join("runs");
    let env: Vec<(&str, String)> = vec![
        ("N", TASKS.to_string()),
        ("CAMPAIGN", campaign.display().to_string()),
        ("RUNS", runs.display().to_string()),
        ("LIFTSIM", liftsim.display().to_string()),
    ];
    let array = format!("--array=0-{}", TASKS - 1);
    let jid = cluster.sbatch(work, &env, &[&array, "--cpus-per-task=1", "sweep-array.sh"])?;
    let merge_cmd = recipe.merge_command(liftsim, &runs);
    let merge1 = cluster.sbatch(
        work,
        &env,
        &[
            &format!("--dependency=afterany:{jid}"),
            "--output=logs/merge-%j.out",
            "--wrap",
            &merge_cmd,
        ],
    )?;

    // Kill one task once it has written a record and before its last.
    let shard = runs.join(format!("shard-{KILLED}"));
    let per_shard = 24 / TASKS;
    let deadline = Instant::now() + Duration::from_secs(300);
    let task = format!("{jid}_{KILLED}");
    loop {
        let n = records(&shard);
        if n >= 1 && n < per_shard {
            cluster.scancel_kill(&task)?;
            break;
        }
        if n >= per_shard {
            return Err(Error::slurm(
                "kill",
                format!("task {task} finished before it could be killed; make the runs longer"),
            ));
        }
        if Instant::now() > deadline {
            return Err(Error::slurm("kill", format!("task {task} never started")));
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    cluster.wait_job(&merge1, Duration::from_secs(600))?;
    let killed_records = records(&shard);
    let before = record_times(&shard);
    if killed_records >= per_shard {
        return Err(Error::slurm(
            "kill",
            format!("task {task} completed all {per_shard} case-seeds despite the kill"),
        ));
    }
    let code = cluster.exit_code(&merge1)?;
    if code != 1 {
        return Err(Error::slurm(
            "merge",
            format!("the merge after the kill exited {code}, expected 1 (a shard incomplete)"),
        ));
    }
    report.push(format!(
        "killed task {task} with {killed_records} of {per_shard} case-seeds recorded; \
         the merge exited 1 ({:.1} s)",
        t0.elapsed().as_secs_f64()
    ));

    // The documented recovery: resubmit the index, merge again.
    let again = cluster.sbatch(
        work,
        &env,
        &[
            &format!("--array={KILLED}"),
            "--cpus-per-task=1",
            "sweep-array.sh",
        ],
    )?;
    let merge2 = cluster.sbatch(
        work,
        &env,
        &[
            &format!("--dependency=afterany:{again}"),
            "--output=logs/merge-%j.out",
            "--wrap",
            &merge_cmd,
        ],
    )?;
    cluster.wait_job(&merge2, Duration::from_secs(600))?;
    let code = cluster.exit_code(&merge2)?;
    if code != 0 {
        return Err(Error::slurm(
            "merge",
            format!(
                "the merge after the resubmission exited {code} (see {})",
                work.join("logs").display()
            ),
        ));
    }
    let after = record_times(&shard);
    if let Some((p, _)) = before.iter().find(|b| !after.contains(b)) {
        return Err(Error::slurm(
            "resume",
            format!("{} was rewritten by the resubmitted task", p.display()),
        ));
    }
    report.push(format!(
        "resubmitted index {KILLED} with --resume: its {} records kept, {} run; merged ({:.1} s)",
        before.len(),
        after.len() - before.len(),
        t0.elapsed().as_secs_f64()
    ));
    drop(cluster);

    // The same campaign on one machine.
    let single = work.join("single");
    run_checked(
        "single-machine sweep",
        Command::new(liftsim)
            .arg("sweep")
            .arg(&campaign)
            .arg("--out")
            .arg(&single)
            .args(["--jobs", "2", "--quiet"]),
    )?;
    let merged = runs.join("merged");
    for f in COMPARED {
        let a = std::fs::read(merged.join(f)).map_err(|e| Error::io(merged.join(f), e))?;
        let b = std::fs::read(single.join(f)).map_err(|e| Error::io(single.join(f), e))?;
        if a != b {
            return Err(Error::slurm(
                "compare",
                format!(
                    "{} differs from {}",
                    merged.join(f).display(),
                    single.join(f).display()
                ),
            ));
        }
    }
    report.push(format!(
        "merged {} bitwise equal to a single-machine liftsim sweep ({:.1} s)",
        COMPARED.join(", "),
        t0.elapsed().as_secs_f64()
    ));
    Ok(())
}
