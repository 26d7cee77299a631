//! A one-node Slurm cluster in a work directory: its own munge key and
//! socket, `slurm.conf` (ports 16817/16818, a node with 2 CPUs, no
//! cgroups, no accounting), `munged`, `slurmctld` and `slurmd` run in the
//! foreground as children of this process and stopped by their pids on
//! drop (SIGTERM, then SIGKILL after 10 s).

use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use crate::{Error, Result};

/// Runs `cmd`, failing the `step` with its output when it exits non-zero.
pub fn run_checked(step: &str, cmd: &mut Command) -> Result<String> {
    let out = cmd
        .output()
        .map_err(|e| Error::slurm(step, format!("cannot start {cmd:?}: {e}")))?;
    if !out.status.success() {
        return Err(Error::slurm(
            step,
            format!(
                "{cmd:?} exited with {}: {}{}",
                out.status,
                String::from_utf8_lossy(&out.stdout),
                String::from_utf8_lossy(&out.stderr)
            ),
        ));
    }
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// The program in `/usr/sbin` (daemons are not on a user's PATH).
fn sbin(program: &str) -> PathBuf {
    ["/usr/sbin", "/sbin"]
        .iter()
        .map(|d| Path::new(d).join(program))
        .find(|p| p.is_file())
        .unwrap_or_else(|| PathBuf::from(program))
}

/// The running cluster.
pub struct Cluster {
    dir: PathBuf,
    conf: PathBuf,
    /// The node's (and controller's) host name.
    pub node: String,
    /// munged, slurmctld, slurmd, in start order.
    daemons: Vec<(&'static str, Child)>,
}

impl Cluster {
    /// Writes the configuration under `dir` and starts the daemons; waits
    /// until the node is idle.
    pub fn start(dir: &Path) -> Result<Self> {
        let mk = |d: &Path| std::fs::create_dir_all(d).map_err(|e| Error::io(d, e));
        for sub in ["munge", "state", "spool", "log"] {
            mk(&dir.join(sub))?;
        }
        let node = run_checked("cluster", Command::new("hostname").arg("-s"))?
            .trim()
            .to_owned();
        let munge = dir.join("munge");
        let key = munge.join("munge.key");
        let mut bytes = vec![0u8; 1024];
        std::fs::File::open("/dev/urandom")
            .and_then(|mut f| f.read_exact(&mut bytes))
            .map_err(|e| Error::io("/dev/urandom", e))?;
        std::fs::write(&key, &bytes).map_err(|e| Error::io(&key, e))?;
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            std::fs::set_permissions(&key, std::fs::Permissions::from_mode(0o400))
                .map_err(|e| Error::io(&key, e))?;
            std::fs::set_permissions(&munge, std::fs::Permissions::from_mode(0o755))
                .map_err(|e| Error::io(&munge, e))?;
        }
        let socket = munge.join("munge.sock");
        let d = dir.display();
        let conf = dir.join("slurm.conf");
        let text = format!(
            "ClusterName=liftsim-e2e\n\
             SlurmctldHost={node}\n\
             SlurmctldPort=16817\n\
             SlurmdPort=16818\n\
             SlurmUser=root\n\
             SlurmdUser=root\n\
             AuthType=auth/munge\n\
             CredType=cred/munge\n\
             AuthInfo=socket={socket}\n\
             StateSaveLocation={d}/state\n\
             SlurmdSpoolDir={d}/spool\n\
             SlurmctldPidFile={d}/slurmctld.pid\n\
             SlurmdPidFile={d}/slurmd.pid\n\
             SlurmctldLogFile={d}/log/slurmctld.log\n\
             SlurmdLogFile={d}/log/slurmd.log\n\
             ProctrackType=proctrack/linuxproc\n\
             TaskPlugin=task/none\n\
             SelectType=select/cons_tres\n\
             SelectTypeParameters=CR_CPU\n\
             SchedulerType=sched/builtin\n\
             JobAcctGatherType=jobacct_gather/none\n\
             AccountingStorageType=accounting_storage/none\n\
             MinJobAge=3600\n\
             MpiDefault=none\n\
             ReturnToService=2\n\
             KillWait=5\n\
             NodeName={node} CPUs=2 State=UNKNOWN\n\
             PartitionName=e2e Nodes={node} Default=YES MaxTime=INFINITE State=UP\n",
            socket = socket.display()
        );
        std::fs::write(&conf, text).map_err(|e| Error::io(&conf, e))?;
        let mut cluster = Self {
            dir: dir.to_owned(),
            conf,
            node,
            daemons: Vec::new(),
        };
        let log = |name: &str| -> Result<Stdio> {
            let p = dir.join("log").join(format!("{name}.out"));
            Ok(std::fs::File::create(&p)
                .map_err(|e| Error::io(&p, e))?
                .into())
        };
        let mut munged = Command::new(sbin("munged"));
        munged
            .args(["--foreground", "--force"])
            .arg(format!("--socket={}", socket.display()))
            .arg(format!("--key-file={}", key.display()))
            .arg(format!("--log-file={d}/log/munged.log"))
            .arg(format!("--pid-file={d}/munge/munged.pid"))
            .arg(format!("--seed-file={d}/munge/munged.seed"));
        cluster.spawn("munged", &mut munged, log("munged")?, log("munged.err")?)?;
        cluster.wait_for("munge socket", || socket.exists())?;
        let mut ctld = Command::new(sbin("slurmctld"));
        ctld.args(["-D", "-i"]);
        cluster.spawn(
            "slurmctld",
            &mut ctld,
            log("slurmctld")?,
            log("slurmctld.err")?,
        )?;
        let conf = cluster.conf.clone();
        let sinfo = || {
            let mut c = Command::new("sinfo");
            c.env("SLURM_CONF", &conf);
            c
        };
        cluster.wait_for("slurmctld", || {
            sinfo().arg("-h").output().is_ok_and(|o| o.status.success())
        })?;
        let mut slurmd = Command::new(sbin("slurmd"));
        slurmd.arg("-D");
        cluster.spawn("slurmd", &mut slurmd, log("slurmd")?, log("slurmd.err")?)?;
        cluster.wait_for("the node to be idle", || {
            sinfo()
                .args(["-h", "-o", "%T"])
                .output()
                .is_ok_and(|o| String::from_utf8_lossy(&o.stdout).trim() == "idle")
        })?;
        Ok(cluster)
    }

    fn spawn(
        &mut self,
        name: &'static str,
        cmd: &mut Command,
        out: Stdio,
        err: Stdio,
    ) -> Result<()> {
        let child = cmd
            .env("SLURM_CONF", &self.conf)
            .stdin(Stdio::null())
            .stdout(out)
            .stderr(err)
            .spawn()
            .map_err(|e| Error::slurm("cluster", format!("cannot start {name}: {e}")))?;
        self.daemons.push((name, child));
        Ok(())
    }

    fn wait_for(&mut self, what: &str, mut ready: impl FnMut() -> bool) -> Result<()> {
        let deadline = Instant::now() + Duration::from_secs(60);
        while !ready() {
            for (name, child) in &mut self.daemons {
                if let Ok(Some(status)) = child.try_wait() {
                    return Err(Error::slurm(
                        "cluster",
                        format!(
                            "{name} exited with {status} (logs in {})",
                            self.dir.join("log").display()
                        ),
                    ));
                }
            }
            if Instant::now() > deadline {
                return Err(Error::slurm(
                    "cluster",
                    format!(
                        "waited 60 s for {what} (logs in {})",
                        self.dir.join("log").display()
                    ),
                ));
            }
            std::thread::sleep(Duration::from_millis(200));
        }
        Ok(())
    }

    /// The daemons' process ids.
    pub fn pids(&self) -> Vec<u32> {
        self.daemons.iter().map(|(_, c)| c.id()).collect()
    }

    /// A Slurm client command talking to this cluster.
    pub fn command(&self, program: &str) -> Command {
        let mut c = Command::new(program);
        c.env("SLURM_CONF", &self.conf);
        c
    }

    /// `sbatch --parsable ARGS` in `cwd` with `env`; the job id.
    pub fn sbatch(&self, cwd: &Path, env: &[(&str, String)], args: &[&str]) -> Result<String> {
        let mut c = self.command("sbatch");
        c.arg("--parsable").args(args).current_dir(cwd);
        for (k, v) in env {
            c.env(k, v);
        }
        let out = run_checked("sbatch", &mut c)?;
        Ok(out.trim().split(';').next().unwrap_or_default().to_owned())
    }

    /// `scancel --signal=KILL --full TASK`: SIGKILL to the batch script and
    /// everything it started.
    pub fn scancel_kill(&self, task: &str) -> Result<()> {
        run_checked(
            "kill",
            self.command("scancel")
                .args(["--signal=KILL", "--full"])
                .arg(task),
        )
        .map(drop)
    }

    fn job_field(&self, job: &str, field: &str) -> Result<String> {
        let out = run_checked(
            "wait",
            self.command("scontrol").args(["show", "job", "-o", job]),
        )?;
        out.split_whitespace()
            .find_map(|kv| kv.strip_prefix(&format!("{field}=")).map(str::to_owned))
            .ok_or_else(|| Error::slurm("wait", format!("job {job}: no {field} in {out}")))
    }

    /// Waits until `job` has ended (any state but pending or running).
    pub fn wait_job(&self, job: &str, timeout: Duration) -> Result<()> {
        let deadline = Instant::now() + timeout;
        loop {
            let state = self.job_field(job, "JobState")?;
            if !matches!(
                state.as_str(),
                "PENDING" | "RUNNING" | "CONFIGURING" | "COMPLETING" | "SUSPENDED"
            ) {
                return Ok(());
            }
            if Instant::now() > deadline {
                return Err(Error::slurm(
                    "wait",
                    format!("job {job} still {state} after {} s", timeout.as_secs()),
                ));
            }
            std::thread::sleep(Duration::from_millis(200));
        }
    }

    /// The exit code of an ended job (`ExitCode=C:S`).
    pub fn exit_code(&self, job: &str) -> Result<i32> {
        let v = self.job_field(job, "ExitCode")?;
        v.split(':')
            .next()
            .and_then(|c| c.parse().ok())
            .ok_or_else(|| Error::slurm("wait", format!("job {job}: ExitCode={v}")))
    }
}

impl Drop for Cluster {
    /// Stops the daemons in reverse start order, each by its pid.
    fn drop(&mut self) {
        for (_, child) in self.daemons.iter_mut().rev() {
            let pid = child.id().to_string();
            let _ = Command::new("kill").args(["-TERM", &pid]).status();
            let deadline = Instant::now() + Duration::from_secs(10);
            loop {
                match child.try_wait() {
                    Ok(Some(_)) | Err(_) => break,
                    Ok(None) if Instant::now() > deadline => {
                        let _ = child.kill();
                        let _ = child.wait();
                        break;
                    }
                    Ok(None) => std::thread::sleep(Duration::from_millis(100)),
                }
            }
        }
    }
}
