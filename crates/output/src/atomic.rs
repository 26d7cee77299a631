//! All-or-nothing file output: every file of a run is first written in full
//! to a temporary file in its target directory (from memory, or streamed
//! as it is rendered), and only when all of them are written are they
//! renamed into place. A failure before that leaves no
//! new file (the temporaries are removed when dropped); the rename itself
//! is atomic per file on POSIX file systems.

use std::io::Write;
use std::path::{Path, PathBuf};

use crate::Error;

/// A set of files to write together.
#[derive(Debug, Default)]
pub struct AtomicFiles {
    files: Vec<(PathBuf, Contents)>,
}

/// A file's contents: in memory until the commit, or already written to
/// its temporary sibling ([`AtomicFiles::stream`]).
#[derive(Debug)]
enum Contents {
    Bytes(Vec<u8>),
    Staged(tempfile::NamedTempFile),
}

/// The directory `path` goes in (created), and a new temporary file there
/// (`.liftsim-*.tmp`, mode 0644 on Unix).
fn temporary_beside(path: &Path) -> Result<tempfile::NamedTempFile, Error> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    std::fs::create_dir_all(&dir).map_err(|source| Error::Io {
        path: dir.clone(),
        source,
    })?;
    let mut builder = tempfile::Builder::new();
    builder.prefix(".liftsim-").suffix(".tmp");
    // Temporary files are created 0600; results are ordinary files.
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o644));
    }
    builder.tempfile_in(&dir).map_err(|source| Error::Io {
        path: path.to_path_buf(),
        source,
    })
}

impl AtomicFiles {
    /// An empty set.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a file with its full contents.
    pub fn add(&mut self, path: impl Into<PathBuf>, contents: Vec<u8>) {
        self.files.push((path.into(), Contents::Bytes(contents)));
    }

    /// Adds a file whose contents `write` streams now, through a buffer,
    /// into its temporary sibling (so they are never all in memory); it is
    /// renamed into place with the others at [`Self::commit`]. An error
    /// from `write` is returned as it is, and the temporary is removed.
    pub fn stream(
        &mut self,
        path: impl Into<PathBuf>,
        write: impl FnOnce(&mut dyn Write) -> Result<(), Error>,
    ) -> Result<(), Error> {
        let path = path.into();
        let io = |source| Error::Io {
            path: path.clone(),
            source,
        };
        let mut tmp = temporary_beside(&path)?;
        {
            let mut w = std::io::BufWriter::with_capacity(1 << 16, tmp.as_file_mut());
            write(&mut w)?;
            w.flush().map_err(io)?;
        }
        tmp.as_file().sync_all().map_err(io)?;
        self.files.push((path, Contents::Staged(tmp)));
        Ok(())
    }

    /// The paths, in the order added.
    pub fn paths(&self) -> impl Iterator<Item = &Path> {
        self.files.iter().map(|(p, _)| p.as_path())
    }

    /// Creates the parent directories, writes every file held in memory to
    /// a temporary sibling, syncs it, then renames them all into place.
    /// Returns the paths written.
    pub fn commit(self) -> Result<Vec<PathBuf>, Error> {
        let mut staged = Vec::with_capacity(self.files.len());
        for (path, contents) in self.files {
            let tmp = match contents {
                Contents::Staged(tmp) => tmp,
                Contents::Bytes(bytes) => {
                    let io = |source| Error::Io {
                        path: path.clone(),
                        source,
                    };
                    let mut tmp = temporary_beside(&path)?;
                    tmp.write_all(&bytes).map_err(io)?;
                    tmp.as_file().sync_all().map_err(io)?;
                    tmp
                }
            };
            staged.push((tmp, path));
        }
        let mut written = Vec::with_capacity(staged.len());
        for (tmp, path) in staged {
            tmp.persist(&path).map_err(|e| Error::Io {
                path: path.clone(),
                source: e.error,
            })?;
            written.push(path);
        }
        Ok(written)
    }
}

/// Writes one file atomically.
pub fn write_atomic(path: &Path, contents: Vec<u8>) -> Result<(), Error> {
    let mut f = AtomicFiles::new();
    f.add(path, contents);
    f.commit().map(|_| ())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_all_files_and_leaves_no_temporaries() {
        let d = tempfile::tempdir().unwrap();
        let mut f = AtomicFiles::new();
        f.add(d.path().join("a.txt"), b"alpha".to_vec());
        f.add(d.path().join("sub/b.txt"), b"beta".to_vec());
        let w = f.commit().unwrap();
        assert_eq!(w.len(), 2);
        assert_eq!(std::fs::read(d.path().join("a.txt")).unwrap(), b"alpha");
        assert_eq!(std::fs::read(d.path().join("sub/b.txt")).unwrap(), b"beta");
        let names: Vec<_> = std::fs::read_dir(d.path())
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names.len(), 2, "{names:?}");
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let mode = std::fs::metadata(d.path().join("a.txt"))
                .unwrap()
                .permissions()
                .mode();
            assert_eq!(mode & 0o777, 0o644);
        }
    }

    #[test]
    fn a_failure_leaves_no_file_at_all() {
        let d = tempfile::tempdir().unwrap();
        // The second file's directory cannot be created (a file is in the way):
        // the first file must not appear either.
        std::fs::write(d.path().join("blocker"), b"x").unwrap();
        let mut f = AtomicFiles::new();
        f.add(d.path().join("good.txt"), b"good".to_vec());
        f.add(d.path().join("blocker/bad.txt"), b"bad".to_vec());
        assert!(f.commit().is_err());
        let names: Vec<_> = std::fs::read_dir(d.path())
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names, vec![std::ffi::OsString::from("blocker")]);
    }

    #[test]
    fn a_streamed_file_appears_only_at_the_commit_and_a_failed_one_never() {
        let d = tempfile::tempdir().unwrap();
        let mut f = AtomicFiles::new();
        f.stream(d.path().join("s.csv"), |w| {
            w.write_all(b"a,b\n1,2\n").map_err(|source| Error::Io {
                path: "s.csv".into(),
                source,
            })
        })
        .unwrap();
        f.add(d.path().join("m.txt"), b"m".to_vec());
        assert!(!d.path().join("s.csv").exists(), "staged, not yet in place");
        let failed = f.stream(d.path().join("bad.csv"), |_| {
            Err(Error::Render {
                what: "bad.csv".into(),
                message: "refused".into(),
            })
        });
        assert!(failed.is_err());
        assert_eq!(f.paths().count(), 2);
        f.commit().unwrap();
        assert_eq!(
            std::fs::read(d.path().join("s.csv")).unwrap(),
            b"a,b\n1,2\n"
        );
        let mut names: Vec<_> = std::fs::read_dir(d.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .collect();
        names.sort();
        assert_eq!(names, ["m.txt", "s.csv"]);
    }

    #[test]
    fn replaces_an_existing_file_whole() {
        let d = tempfile::tempdir().unwrap();
        let p = d.path().join("x.csv");
        std::fs::write(&p, b"old contents that are longer").unwrap();
        write_atomic(&p, b"new".to_vec()).unwrap();
        assert_eq!(std::fs::read(&p).unwrap(), b"new");
    }
}
