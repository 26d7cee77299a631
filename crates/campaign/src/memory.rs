//! Peak resident memory of this process, for `--verbose` and the
//! performance notes.

/// The peak resident set size (`VmHWM` of `/proc/self/status`), KiB;
/// `None` where that file does not exist (not Linux).
pub fn peak_rss_kib() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    parse_vmhwm(&status)
}

/// The `VmHWM:` value of a `/proc/<pid>/status` text, KiB.
pub fn parse_vmhwm(status: &str) -> Option<u64> {
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmHWM:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_the_high_water_mark() {
        let s = "Name:\txtask\nVmPeak:\t  10 kB\nVmHWM:\t    5120 kB\nVmRSS:\t 4000 kB\n";
        assert_eq!(parse_vmhwm(s), Some(5120));
        assert_eq!(parse_vmhwm("Name: x\n"), None);
    }
}
