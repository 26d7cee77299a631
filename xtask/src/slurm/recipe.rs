//! The Slurm recipe as docs/campaigns.md writes it: the array script (the
//! `bash` block with `#SBATCH --array`) and the submission block (the one
//! with `sbatch --parsable sweep-array.sh`), whose merge command the test
//! runs with its own paths.

use std::path::Path;

use crate::{Error, Result};

/// The two code blocks of the recipe.
#[derive(Debug, Clone, PartialEq)]
pub struct Recipe {
    /// `sweep-array.sh`, byte for byte.
    pub script: String,
    /// The `--wrap` command of the merge job, unquoted.
    pub merge: String,
}

/// The bodies of the ```` ```bash ```` blocks of a Markdown text.
fn bash_blocks(doc: &str) -> Vec<String> {
    let mut blocks = Vec::new();
    let mut current: Option<String> = None;
    for line in doc.lines() {
        match &mut current {
            None if line.trim_start() == "```bash" => current = Some(String::new()),
            Some(b) if line.trim_start() == "```" => {
                blocks.push(std::mem::take(b));
                current = None;
            }
            Some(b) => {
                b.push_str(line);
                b.push('\n');
            }
            None => {}
        }
    }
    blocks
}

impl Recipe {
    /// Reads the recipe from docs/campaigns.md's text.
    pub fn from_doc(doc: &str) -> Result<Self> {
        let blocks = bash_blocks(doc);
        let script = blocks
            .iter()
            .find(|b| b.starts_with("#!/bin/bash") && b.contains("#SBATCH --array"))
            .ok_or_else(|| {
                Error::slurm(
                    "recipe",
                    "docs/campaigns.md has no ```bash block with #SBATCH --array",
                )
            })?
            .clone();
        let submit = blocks
            .iter()
            .find(|b| b.contains("sbatch --parsable sweep-array.sh"))
            .ok_or_else(|| {
                Error::slurm(
                    "recipe",
                    "docs/campaigns.md has no block with `sbatch --parsable sweep-array.sh`",
                )
            })?;
        if !submit.contains("--dependency=afterany:$jid") {
            return Err(Error::slurm(
                "recipe",
                "the submission block's merge job does not depend on the array (afterany)",
            ));
        }
        let merge = submit
            .split('"')
            .find(|s| s.contains(" merge "))
            .ok_or_else(|| {
                Error::slurm("recipe", "the submission block has no quoted merge command")
            })?
            .to_owned();
        Ok(Self { script, merge })
    }

    /// The merge command with the test's executable and runs directory in
    /// place of `target/release/liftsim` and `runs/operability`.
    pub fn merge_command(&self, liftsim: &Path, runs: &Path) -> String {
        self.merge
            .replace("target/release/liftsim", &liftsim.display().to_string())
            .replace("runs/operability", &runs.display().to_string())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_documented_recipe_reads() {
        let doc =
            std::fs::read_to_string(crate::validate::workspace_root().join("docs/campaigns.md"))
                .unwrap();
        let r = Recipe::from_doc(&doc).unwrap();
        assert!(r.script.contains("--resume"), "{}", r.script);
        assert!(r.script.contains("N=${N:-16}"), "{}", r.script);
        assert_eq!(
            r.merge_command(Path::new("/x/liftsim"), Path::new("/w/runs")),
            "/x/liftsim merge --out /w/runs/merged /w/runs/shard-*"
        );
    }

    #[test]
    fn a_doc_without_the_recipe_is_an_error() {
        let e = Recipe::from_doc("# nothing\n```bash\necho\n```\n").unwrap_err();
        assert!(e.to_string().contains("#SBATCH --array"), "{e}");
    }
}
