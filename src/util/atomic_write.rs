//! Writing files so that a reader never sees a half-written one, through
//! the `tempfile` crate.
//!
//! * [`write_atomic`]: the bytes go to a [`tempfile::NamedTempFile`] beside
//!   the target, which is then persisted (renamed) over it. A symlink is
//!   written through: the temporary file goes beside the symlink's target,
//!   which is replaced (the link stays). An existing file keeps its
//!   permissions. A target that is not a regular file (`/dev/null`, a FIFO)
//!   is written into directly: a rename would replace the device or pipe.
//! * [`write_together`]: several files of one directory replaced as one
//!   (the PDDL pair, the generator's five files): written into a
//!   [`tempfile::TempDir`] beside the target directory, which is swapped
//!   with it in one `renameat2(RENAME_EXCHANGE)`, so a reader sees all the
//!   old files or all the new ones. Where the directory cannot be swapped,
//!   the files are renamed one after the other, Ctrl-C held off between.
//!
//! Temporary names are `.NAME.XXXXXX.foon-tmp` (NAME the target's, cut to
//! 80 bytes; X random). An error or a panic removes them (the `tempfile`
//! guards' `Drop`); the Ctrl-C handler removes those being written before it
//! ends the process ([`abandon_all`]), which is why each is also kept in a
//! list while it exists. A process killed outright (SIGKILL, a crash) leaves
//! them, and nothing removes them on its own: another process's temporary
//! file cannot be told from a live one safely (docs/decisions.md).

use crate::error::{Error, Result};
use std::ffi::OsStr;
use std::fs::{self, File, OpenOptions};
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::sync::{Mutex, MutexGuard};

/// What ends our temporary names.
const SUFFIX: &str = ".foon-tmp";
/// How much of the target's name a temporary name keeps, in bytes.
const NAME_KEEP: usize = 80;
/// Bytes written between two checks of the stop flag.
const CHUNK: usize = 1 << 20;
/// Symlinks followed before giving up.
const MAX_LINKS: usize = 40;

/// Writes `bytes` to `path` whole: a temporary file beside the target, then
/// a rename over it. An error leaves the old file (or none) and no
/// temporary file.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let shown = path.display().to_string();
    // `-o /dev/stdout` (or `/dev/fd/N`, `/proc/self/fd/N`) names a file
    // this process already has open, maybe a shell's `>> log` or a pipe:
    // written through that descriptor (standard output and error) or the
    // same pipe or file reopened for appending, never by replacing the file
    // it leads to.
    if let Some(fd) = own_descriptor(path) {
        let mut f = open_descriptor(fd).map_err(|e| Error::io(&shown, e))?;
        return write_chunks(&mut f, bytes, &|| false, &shown);
    }
    let target = resolve(path).map_err(|e| Error::io(&shown, e))?;
    // A device, a pipe or a socket is written into: renaming a file over it
    // would replace the device node itself.
    if fs::metadata(&target).is_ok_and(|m| !m.is_file() && !m.is_dir()) {
        let mut f = OpenOptions::new()
            .write(true)
            .open(&target)
            .map_err(|e| Error::io(&shown, e))?;
        return write_chunks(&mut f, bytes, &|| false, &shown);
    }
    let prepared = prepare(shown, target, bytes, &|| false)?;
    commit_all(vec![prepared])
}

/// How [`write_together`] replaced the files.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Together {
    /// The directory was swapped with a new one in one rename: a reader
    /// sees all the old files or all the new ones.
    Swapped,
    /// The files were renamed one after the other (the directory could not
    /// be swapped); Ctrl-C cannot come between two renames, SIGKILL can.
    OneByOne,
}

/// Writes `files` (name, bytes) into `dir` as one: all of them replaced, or
/// none. `dir` is created if missing; its other entries are kept (carried
/// into the new directory as hard links, symlinks copied). The directory is
/// swapped unless it cannot be: it is the current directory, holds a
/// subdirectory or a special file, one of the files is a symlink, or the
/// file system has no `RENAME_EXCHANGE` (then [`Together::OneByOne`]).
/// `stop` is asked between files and every MiB written; when it says stop,
/// nothing is written and the error is [`Error::Interrupted`].
pub fn write_together(
    dir: &Path,
    files: &[(&str, &[u8])],
    stop: &dyn Fn() -> bool,
) -> Result<Together> {
    let shown = dir.display().to_string();
    let real = resolve(dir).map_err(|e| Error::io(&shown, e))?;
    let meta = match fs::metadata(&real) {
        Ok(m) if m.is_dir() => Some(m),
        Ok(_) => {
            // What creating the directory says ("File exists").
            let e = fs::create_dir(&real)
                .err()
                .unwrap_or_else(|| io::ErrorKind::AlreadyExists.into());
            return Err(Error::io(&shown, e));
        }
        Err(e) if e.kind() == io::ErrorKind::NotFound => None,
        Err(e) => return Err(Error::io(&shown, e)),
    };
    let parent = match (real.parent(), real.file_name()) {
        (Some(p), Some(_)) if p.as_os_str().is_empty() => Some(Path::new(".")),
        (Some(p), Some(_)) => Some(p),
        _ => None,
    };
    if let Some(parent) = parent
        && let Some(carry) = carry_over(&real, meta.as_ref(), files)
        && let Some(done) = swap(&real, &shown, parent, meta.as_ref(), files, &carry, stop)?
    {
        return Ok(done);
    }
    fs::create_dir_all(&real).map_err(|e| Error::io(&shown, e))?;
    let mut prepared = Vec::with_capacity(files.len());
    for (name, bytes) in files {
        let path = dir.join(name);
        let shown = path.display().to_string();
        let target = resolve(&path).map_err(|e| Error::io(&shown, e))?;
        prepared.push(prepare(shown, target, bytes, stop)?);
    }
    if stop() {
        return Err(nothing_written());
    }
    commit_all(prepared)?;
    Ok(Together::OneByOne)
}

/// What the Ctrl-C handler holds while it ends the process: every temporary
/// file and directory being written is removed, and none can be created or
/// renamed any more.
pub struct Abandoned {
    _held: MutexGuard<'static, Live>,
}

/// Removes every temporary file and directory being written and keeps them
/// from being created or renamed until the process ends: the Ctrl-C
/// handler calls this, then exits while holding the result.
pub fn abandon_all() -> Abandoned {
    let live = live();
    for (_, path) in &live.paths {
        let _ = fs::remove_file(path).or_else(|_| fs::remove_dir_all(path));
    }
    Abandoned { _held: live }
}

/// Whether `name` is one of our temporary files or directories.
pub fn is_temporary(name: &str) -> bool {
    name.starts_with('.') && name.ends_with(SUFFIX)
}

// ---------------------------------------------------------------------------
// The temporary paths that exist now, for the Ctrl-C handler.

/// The temporary files and directories being written.
pub struct Live {
    next: u64,
    paths: Vec<(u64, PathBuf)>,
}

static LIVE: Mutex<Live> = Mutex::new(Live {
    next: 0,
    paths: Vec::new(),
});

fn live() -> MutexGuard<'static, Live> {
    LIVE.lock().unwrap_or_else(|e| e.into_inner())
}

/// A temporary path's place in [`LIVE`]: taken out when dropped (after the
/// path itself is gone, since a guard's fields drop before it) or when the
/// path is renamed into place. Id 0 is no place.
struct Ticket(u64);

impl Drop for Ticket {
    fn drop(&mut self) {
        if self.0 != 0 {
            live().paths.retain(|(i, _)| *i != self.0);
        }
    }
}

/// Creates a temporary path with `make` and lists it, under the lock, so
/// that Ctrl-C comes before it exists or after it is listed.
fn listed<T>(
    make: impl FnOnce() -> io::Result<T>,
    path: impl Fn(&T) -> &Path,
) -> io::Result<(T, Ticket)> {
    let mut live = live();
    let t = make()?;
    live.next += 1;
    let id = live.next;
    live.paths.push((id, path(&t).to_path_buf()));
    Ok((t, Ticket(id)))
}

/// The start of a temporary name beside a target named `name`.
fn prefix(name: &OsStr) -> String {
    let name = name.to_string_lossy();
    let mut end = name.len().min(NAME_KEEP);
    while !name.is_char_boundary(end) {
        end -= 1;
    }
    format!(".{}.", &name[..end])
}

/// What a plain create gives (what the umask leaves of it), where a
/// `tempfile` would be private.
#[cfg(unix)]
fn usual_mode(b: &mut tempfile::Builder<'_, '_>, mode: u32) {
    use std::os::unix::fs::PermissionsExt;
    b.permissions(fs::Permissions::from_mode(mode));
}

#[cfg(not(unix))]
fn usual_mode(_: &mut tempfile::Builder<'_, '_>, _: u32) {}

/// A temporary directory, listed. (Field order matters: the directory is
/// removed before its ticket is given back.)
struct ListedDir {
    dir: tempfile::TempDir,
    ticket: Ticket,
}

// ---------------------------------------------------------------------------
// One file.

/// A temporary file written whole, waiting for its rename. (Field order
/// matters: the file is removed before its ticket is given back.)
struct Prepared {
    file: tempfile::NamedTempFile,
    ticket: Ticket,
    target: PathBuf,
    shown: String,
}

/// Writes `bytes` to a temporary file beside `target`, already resolved
/// (`shown` is the path as given).
fn prepare(
    shown: String,
    target: PathBuf,
    bytes: &[u8],
    stop: &dyn Fn() -> bool,
) -> Result<Prepared> {
    let io_err = |e| Error::io(&shown, e);
    let Some(name) = target.file_name() else {
        return Err(Error::Usage(format!(
            "{shown}: not a file path: expected the name of a file to write"
        )));
    };
    let dir = match target.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let existing = fs::metadata(&target).ok().filter(|m| m.is_file());
    let prefix = prefix(name);
    let mut b = tempfile::Builder::new();
    b.prefix(&prefix).suffix(SUFFIX);
    // A file that replaces one is private until it is given that one's mode.
    if existing.is_none() {
        usual_mode(&mut b, 0o666);
    }
    let (mut file, ticket) = listed(|| b.tempfile_in(dir), |f| f.path()).map_err(io_err)?;
    write_chunks(file.as_file_mut(), bytes, stop, &shown)?;
    if let Some(m) = &existing {
        file.as_file()
            .set_permissions(m.permissions())
            .map_err(io_err)?;
    }
    file.as_file().sync_all().map_err(io_err)?;
    Ok(Prepared {
        file,
        ticket,
        target,
        shown,
    })
}

fn write_chunks(f: &mut File, bytes: &[u8], stop: &dyn Fn() -> bool, shown: &str) -> Result<()> {
    for chunk in bytes.chunks(CHUNK) {
        if stop() {
            return Err(nothing_written());
        }
        f.write_all(chunk).map_err(|e| Error::io(shown, e))?;
    }
    Ok(())
}

fn nothing_written() -> Error {
    Error::Interrupted("nothing was written".into())
}

/// Renames every prepared file over its target, with the list held so that
/// Ctrl-C comes before the first rename or after the last.
fn commit_all(prepared: Vec<Prepared>) -> Result<()> {
    let mut unused = Vec::new();
    let mut tickets = Vec::new();
    let mut result = Ok(());
    let mut live = live();
    for p in prepared {
        let Prepared {
            file,
            mut ticket,
            target,
            shown,
        } = p;
        if result.is_err() {
            unused.push(file);
            tickets.push(ticket);
            continue;
        }
        match file.persist(&target) {
            Ok(_) => {
                live.paths.retain(|(i, _)| *i != ticket.0);
                ticket.0 = 0;
            }
            Err(e) => {
                result = Err(Error::io(&shown, e.error));
                unused.push(e.file);
                tickets.push(ticket);
            }
        }
    }
    drop(live);
    // The files not renamed are removed, then their tickets given back.
    drop(unused);
    drop(tickets);
    result
}

/// The descriptor of this process that `path` names, through its chain of
/// symlinks: `/dev/stdout` and `/dev/stderr`, `/dev/fd/N`, and
/// `/proc/self/fd/N` (also `/proc/thread-self/…` and `/proc/PID/…` with
/// our PID), as Linux spells them.
fn own_descriptor(path: &Path) -> Option<i32> {
    let p = follow(path, |p| descriptor_name(p).is_some()).ok()?;
    descriptor_name(&p)
}

/// The descriptor a path spells, if it is one of ours by its name alone.
fn descriptor_name(p: &Path) -> Option<i32> {
    let s = p.to_str()?;
    match s {
        "/dev/stdout" => return Some(1),
        "/dev/stderr" => return Some(2),
        _ => {}
    }
    let pid = std::process::id().to_string();
    let n = s
        .strip_prefix("/dev/fd/")
        .or_else(|| s.strip_prefix("/proc/self/fd/"))
        .or_else(|| s.strip_prefix("/proc/thread-self/fd/"))
        .or_else(|| {
            s.strip_prefix("/proc/")?
                .strip_prefix(pid.as_str())?
                .strip_prefix("/fd/")
        })?;
    n.parse().ok()
}

#[cfg(unix)]
fn open_descriptor(fd: i32) -> io::Result<File> {
    use std::os::fd::AsFd;
    // Standard output and error through std's own handles.
    let handle = match fd {
        1 => Some(std::io::stdout().as_fd().try_clone_to_owned()),
        2 => Some(std::io::stderr().as_fd().try_clone_to_owned()),
        _ => None,
    };
    if let Some(handle) = handle {
        return handle.map(File::from);
    }
    // Any other descriptor is opened again through `/proc/self/fd`, which
    // needs no raw descriptor handling: a pipe or a terminal is the same
    // one, and a file is appended to (as a shell's `>> log` is; `3> out`
    // is empty, so its end is its offset). A socket cannot be opened so.
    OpenOptions::new()
        .append(true)
        .open(format!("/proc/self/fd/{fd}"))
}

#[cfg(not(unix))]
fn open_descriptor(_: i32) -> io::Result<File> {
    Err(io::Error::other("no file descriptors here"))
}

/// The file a path names, symlinks followed (a dangling one names the file
/// it would point to).
fn resolve(path: &Path) -> io::Result<PathBuf> {
    follow(path, |_| false)
}

/// Follows `path`'s chain of symlinks to its end, or to the first path
/// `stop` accepts.
fn follow(path: &Path, stop: impl Fn(&Path) -> bool) -> io::Result<PathBuf> {
    let mut p = path.to_path_buf();
    for _ in 0..MAX_LINKS {
        if stop(&p) {
            return Ok(p);
        }
        match fs::symlink_metadata(&p) {
            Ok(m) if m.file_type().is_symlink() => {
                let to = fs::read_link(&p)?;
                p = match p.parent() {
                    Some(dir) if to.is_relative() => dir.join(to),
                    _ => to,
                };
            }
            _ => return Ok(p),
        }
    }
    Err(io::Error::other("too many levels of symbolic links"))
}

// ---------------------------------------------------------------------------
// Files together: a directory swapped.

/// An entry of the old directory that the new one must hold too.
enum Carry {
    Link(std::ffi::OsString),
    Symlink(std::ffi::OsString, PathBuf),
}

/// What the new directory must carry over from `dir`, or `None` when `dir`
/// cannot be swapped.
fn carry_over(
    dir: &Path,
    meta: Option<&fs::Metadata>,
    files: &[(&str, &[u8])],
) -> Option<Vec<Carry>> {
    let Some(meta) = meta else {
        return Some(Vec::new());
    };
    if is_current_dir(meta) {
        return None;
    }
    let mut carry = Vec::new();
    for e in fs::read_dir(dir).ok()? {
        let e = e.ok()?;
        let name = e.file_name();
        let t = e.file_type().ok()?;
        let ours = files.iter().any(|(n, _)| OsStr::new(n) == name);
        if t.is_file() {
            if !ours {
                carry.push(Carry::Link(name));
            }
        } else if t.is_symlink() && !ours {
            carry.push(Carry::Symlink(name, fs::read_link(e.path()).ok()?));
        } else {
            return None;
        }
    }
    Some(carry)
}

#[cfg(unix)]
fn is_current_dir(meta: &fs::Metadata) -> bool {
    use std::os::unix::fs::MetadataExt;
    fs::metadata(".").is_ok_and(|c| c.dev() == meta.dev() && c.ino() == meta.ino())
}

#[cfg(not(unix))]
fn is_current_dir(_: &fs::Metadata) -> bool {
    true
}

/// Writes the files into a new sibling of `dir` and swaps it in; `None`
/// when the file system will not (then nothing was changed).
fn swap(
    dir: &Path,
    shown: &str,
    parent: &Path,
    meta: Option<&fs::Metadata>,
    files: &[(&str, &[u8])],
    carry: &[Carry],
    stop: &dyn Fn() -> bool,
) -> Result<Option<Together>> {
    let io_err = |e| Error::io(shown, e);
    let prefix = prefix(dir.file_name().expect("a directory with a name"));
    let mut b = tempfile::Builder::new();
    b.prefix(&prefix).suffix(SUFFIX);
    if meta.is_none() {
        usual_mode(&mut b, 0o777);
    }
    // A parent we may not write to: the files go into `dir` one by one.
    let Ok((dir_made, ticket)) = listed(|| b.tempdir_in(parent), |d| d.path()) else {
        return Ok(None);
    };
    let new = ListedDir {
        dir: dir_made,
        ticket,
    };
    let new_path = new.dir.path().to_path_buf();
    if let Some(m) = meta {
        fs::set_permissions(&new_path, m.permissions()).map_err(io_err)?;
    }
    for (file, bytes) in files {
        if stop() {
            return Err(nothing_written());
        }
        let shown = dir.join(file).display().to_string();
        let old = meta.and_then(|_| fs::metadata(dir.join(file)).ok());
        // Created under the lock, so that nothing is added to the
        // directory once the Ctrl-C handler has removed it.
        let mut f = {
            let _live = live();
            File::create_new(new_path.join(file)).map_err(|e| Error::io(&shown, e))?
        };
        write_chunks(&mut f, bytes, stop, &shown)?;
        if let Some(m) = old {
            f.set_permissions(m.permissions())
                .map_err(|e| Error::io(&shown, e))?;
        }
        f.sync_all().map_err(|e| Error::io(&shown, e))?;
    }
    for c in carry {
        let _live = live();
        let made = match c {
            Carry::Link(n) => fs::hard_link(dir.join(n), new_path.join(n)),
            Carry::Symlink(n, to) => symlink(to, &new_path.join(n)),
        };
        if made.is_err() {
            // Another file system, or one without hard links: no swap.
            return Ok(None);
        }
    }
    sync_dir(&new_path);
    if stop() {
        return Err(nothing_written());
    }
    let live = live();
    if meta.is_some() {
        match exchange(&new_path, dir) {
            Ok(()) => {}
            Err(e) if cannot_exchange(&e) => return Ok(None),
            Err(e) => return Err(io_err(e)),
        }
        // `new` now names the old directory, removed when dropped.
        drop(live);
        sync_dir(parent);
        drop(new);
    } else {
        fs::rename(&new_path, dir).map_err(io_err)?;
        let ListedDir { dir, mut ticket } = new;
        let _ = dir.keep();
        let mut live = live;
        live.paths.retain(|(i, _)| *i != ticket.0);
        ticket.0 = 0;
        drop(live);
        sync_dir(parent);
    }
    Ok(Some(Together::Swapped))
}

#[cfg(unix)]
fn symlink(to: &Path, at: &Path) -> io::Result<()> {
    std::os::unix::fs::symlink(to, at)
}

#[cfg(not(unix))]
fn symlink(_: &Path, _: &Path) -> io::Result<()> {
    Err(io::ErrorKind::Unsupported.into())
}

fn sync_dir(dir: &Path) {
    if let Ok(d) = File::open(dir) {
        let _ = d.sync_all();
    }
}

/// Swaps two paths in one step (Linux's `renameat2` with `RENAME_EXCHANGE`).
#[cfg(target_os = "linux")]
fn exchange(a: &Path, b: &Path) -> io::Result<()> {
    use rustix::fs::{CWD, RenameFlags, renameat_with};
    renameat_with(CWD, a, CWD, b, RenameFlags::EXCHANGE).map_err(io::Error::from)
}

#[cfg(not(target_os = "linux"))]
fn exchange(_: &Path, _: &Path) -> io::Result<()> {
    Err(io::ErrorKind::Unsupported.into())
}

/// The swap is not possible here (old kernel, file system, mount point).
fn cannot_exchange(e: &io::Error) -> bool {
    #[cfg(unix)]
    if matches!(
        e.raw_os_error(),
        Some(libc::EINVAL | libc::ENOSYS | libc::EXDEV | libc::EPERM | libc::EBUSY)
    ) {
        return true;
    }
    e.kind() == io::ErrorKind::Unsupported
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn replaces_the_file_and_leaves_no_temporary() {
        let d = tempfile::tempdir().unwrap();
        let p = d.path().join("out.txt");
        fs::write(&p, "old").unwrap();
        write_atomic(&p, b"new").unwrap();
        assert_eq!(fs::read_to_string(&p).unwrap(), "new");
        assert_eq!(names(d.path()), ["out.txt"]);
    }

    #[test]
    fn a_failed_write_leaves_the_old_file() {
        let d = tempfile::tempdir().unwrap();
        let p = d.path().join("missing-dir").join("out.txt");
        assert!(write_atomic(&p, b"x").is_err());
    }

    #[test]
    fn temporary_names_are_told_apart() {
        assert_eq!(prefix(OsStr::new("FOON.txt")), ".FOON.txt.");
        assert!(is_temporary(".FOON.txt.a1B2c3.foon-tmp"));
        assert!(!is_temporary("FOON.txt"));
        assert!(!is_temporary(".FOON.txt.tmp99"));
        let long = "é".repeat(200);
        assert!(prefix(OsStr::new(&long)).len() <= NAME_KEEP + 2);
    }

    #[cfg(unix)]
    #[test]
    fn a_new_file_gets_the_usual_mode_not_a_private_one() {
        use std::os::unix::fs::PermissionsExt;
        let d = tempfile::tempdir().unwrap();
        let p = d.path().join("new.txt");
        write_atomic(&p, b"x").unwrap();
        let beside = d.path().join("plain.txt");
        fs::write(&beside, "x").unwrap();
        let mode = |p: &Path| fs::metadata(p).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode(&p), mode(&beside));
    }

    #[cfg(unix)]
    #[test]
    fn an_existing_file_keeps_its_mode_and_a_symlink_is_written_through() {
        use std::os::unix::fs::PermissionsExt;
        let d = tempfile::tempdir().unwrap();
        let target = d.path().join("real.txt");
        fs::write(&target, "old").unwrap();
        fs::set_permissions(&target, fs::Permissions::from_mode(0o640)).unwrap();
        let link = d.path().join("link.txt");
        std::os::unix::fs::symlink("real.txt", &link).unwrap();
        write_atomic(&link, b"new").unwrap();
        assert!(
            fs::symlink_metadata(&link)
                .unwrap()
                .file_type()
                .is_symlink()
        );
        assert_eq!(fs::read_to_string(&target).unwrap(), "new");
        let mode = fs::metadata(&target).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode, 0o640);
        assert_eq!(names(d.path()), ["link.txt", "real.txt"]);
    }

    /// `-o /dev/fd/N` for a descriptor a shell opened as `N>> log`: the
    /// log is appended to, not replaced (the descriptor is reopened).
    #[cfg(unix)]
    #[test]
    fn an_open_descriptor_is_appended_to() {
        use std::os::fd::AsRawFd;
        let d = tempfile::tempdir().unwrap();
        let log = d.path().join("log");
        fs::write(&log, "earlier\n").unwrap();
        let held = OpenOptions::new().append(true).open(&log).unwrap();
        let name = format!("/dev/fd/{}", held.as_raw_fd());
        write_atomic(Path::new(&name), b"later\n").unwrap();
        assert_eq!(fs::read_to_string(&log).unwrap(), "earlier\nlater\n");
        assert_eq!(names(d.path()), ["log"]);
    }

    #[cfg(unix)]
    #[test]
    fn a_fifo_is_written_into_not_replaced() {
        use std::os::unix::fs::FileTypeExt;
        let d = tempfile::tempdir().unwrap();
        let fifo = d.path().join("pipe");
        rustix::fs::mknodat(
            rustix::fs::CWD,
            &fifo,
            rustix::fs::FileType::Fifo,
            rustix::fs::Mode::from_raw_mode(0o600),
            0,
        )
        .unwrap();
        let reader = {
            let fifo = fifo.clone();
            std::thread::spawn(move || fs::read(fifo).unwrap())
        };
        write_atomic(&fifo, b"through the pipe").unwrap();
        assert!(fs::symlink_metadata(&fifo).unwrap().file_type().is_fifo());
        assert_eq!(reader.join().unwrap(), b"through the pipe");
        assert_eq!(names(d.path()), ["pipe"]);
    }

    #[test]
    fn files_together_swap_the_directory_and_keep_other_files() {
        let d = tempfile::tempdir().unwrap();
        let out = d.path().join("pair");
        let r = write_together(&out, &[("a", b"1"), ("b", b"1")], &|| false).unwrap();
        assert_eq!(r, Together::Swapped);
        fs::write(out.join("notes"), "mine").unwrap();
        let r = write_together(&out, &[("a", b"2"), ("b", b"2")], &|| false).unwrap();
        assert_eq!(r, Together::Swapped);
        assert_eq!(names(&out), ["a", "b", "notes"]);
        assert_eq!(fs::read_to_string(out.join("a")).unwrap(), "2");
        assert_eq!(fs::read_to_string(out.join("notes")).unwrap(), "mine");
        assert_eq!(names(d.path()), ["pair"], "no temporary left beside it");
    }

    #[test]
    fn files_together_one_by_one_where_the_directory_cannot_be_swapped() {
        let d = tempfile::tempdir().unwrap();
        let out = d.path().join("pair");
        fs::create_dir_all(out.join("sub")).unwrap();
        let r = write_together(&out, &[("a", b"1"), ("b", b"1")], &|| false).unwrap();
        assert_eq!(r, Together::OneByOne);
        assert_eq!(names(&out), ["a", "b", "sub"]);
    }

    #[cfg(unix)]
    #[test]
    fn files_together_in_a_directory_whose_parent_is_read_only() {
        use std::os::unix::fs::PermissionsExt;
        let d = tempfile::tempdir().unwrap();
        let parent = d.path().join("locked");
        let out = parent.join("pair");
        fs::create_dir_all(&out).unwrap();
        fs::set_permissions(&parent, fs::Permissions::from_mode(0o555)).unwrap();
        let r = write_together(&out, &[("a", b"1"), ("b", b"1")], &|| false);
        fs::set_permissions(&parent, fs::Permissions::from_mode(0o755)).unwrap();
        // Root may write anyway (then the directory is swapped).
        assert!(r.is_ok(), "{r:?}");
        assert_eq!(names(&out), ["a", "b"]);
        assert_eq!(names(&parent), ["pair"]);
    }

    #[test]
    fn files_together_stopped_write_nothing() {
        let d = tempfile::tempdir().unwrap();
        let out = d.path().join("pair");
        let e = write_together(&out, &[("a", b"1"), ("b", b"1")], &|| true).unwrap_err();
        assert!(matches!(e, Error::Interrupted(_)), "{e}");
        assert!(names(d.path()).is_empty(), "{:?}", names(d.path()));
    }
}
