//! Writing files so that a reader never sees a half-written one, and so
//! that nothing of ours is left behind.
//!
//! * [`write_atomic`]: the bytes go to a temporary file beside the target,
//!   which is then renamed over it. A symlink is written through: the
//!   temporary file goes beside the symlink's target, which is replaced
//!   (the link stays). An existing file keeps its permissions. A target
//!   that is not a regular file (`/dev/null`, a FIFO) is written into
//!   directly: a rename would replace the device or pipe itself.
//! * [`write_together`]: several files of one directory replaced as one
//!   (the PDDL pair, the generator's five files): written into a fresh
//!   sibling directory that is swapped with the target directory in one
//!   `renameat2(RENAME_EXCHANGE)`, so a reader sees all the old files or all
//!   the new ones. Where the directory cannot be swapped, the files are
//!   renamed one after the other, Ctrl-C held off between them.
//!
//! Temporary files and directories are named `.NAME.foon-tmp-PID-START-N`
//! (NAME the target's name, cut to 80 bytes; PID and START the writing
//! process's id and start time; N a counter). They go away on every exit we
//! control: on an error (or a panic) they are removed, and the Ctrl-C
//! handler removes those being written before it ends the process (see
//! [`abandon_all`]). A process killed outright (SIGKILL, a crash) leaves
//! them; the next write into the same directory removes those whose process
//! is gone (PID not running, or running with another start time).

use crate::error::{Error, Result};
use std::collections::HashSet;
use std::ffi::{OsStr, OsString};
use std::fs::{self, File, OpenOptions};
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Mutex, MutexGuard, OnceLock};

/// What marks our temporary names.
const MARK: &str = ".foon-tmp-";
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
    // written through that descriptor, as the shell opened it (appending,
    // at its offset), never by opening or replacing the file it leads to.
    if let Some(fd) = own_descriptor(path) {
        let mut f = dup_descriptor(fd).map_err(|e| Error::io(&shown, e))?;
        return write_chunks(&mut f, bytes, &|| false, &shown);
    }
    let target = resolve(path).map_err(|e| Error::io(&shown, e))?;
    // A device, a pipe or a socket (`-o /dev/null`, `-o /dev/stdout`, a
    // FIFO) is written into: renaming a file over it would replace the
    // device node itself.
    if fs::metadata(&target).is_ok_and(|m| !m.is_file() && !m.is_dir()) {
        let mut f = OpenOptions::new()
            .write(true)
            .open(&target)
            .map_err(|e| Error::io(&shown, e))?;
        return write_chunks(&mut f, bytes, &|| false, &shown);
    }
    let prepared = prepare_at(shown, target, bytes, &|| false)?;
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
    if let Some(p) = parent {
        clean_stale(p);
    }
    if meta.is_some() {
        clean_stale(&real);
    }
    if let Some(parent) = parent
        && let Some(carry) = carry_over(&real, meta.as_ref(), files)
        && let Some(done) = swap(&real, &shown, parent, meta.as_ref(), files, &carry, stop)?
    {
        return Ok(done);
    }
    fs::create_dir_all(&real).map_err(|e| Error::io(&shown, e))?;
    let mut prepared = Vec::with_capacity(files.len());
    for (name, bytes) in files {
        prepared.push(prepare(&dir.join(name), bytes, stop)?);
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
    _held: MutexGuard<'static, Registry>,
}

/// Removes every temporary file and directory being written and keeps them
/// from being created or renamed until the process ends: the Ctrl-C
/// handler calls this, then exits while holding the result.
pub fn abandon_all() -> Abandoned {
    let reg = registry();
    for (_, path, dir) in &reg.live {
        remove(path, *dir);
    }
    Abandoned { _held: reg }
}

// ---------------------------------------------------------------------------
// Temporary files, registered while they exist.

/// The temporary files and directories being written.
pub struct Registry {
    next: u64,
    live: Vec<(u64, PathBuf, bool)>,
}

static REGISTRY: Mutex<Registry> = Mutex::new(Registry {
    next: 0,
    live: Vec::new(),
});

fn registry() -> MutexGuard<'static, Registry> {
    REGISTRY.lock().unwrap_or_else(|e| e.into_inner())
}

impl Registry {
    fn add(&mut self, path: PathBuf, dir: bool) -> u64 {
        self.next += 1;
        self.live.push((self.next, path, dir));
        self.next
    }

    fn forget(&mut self, id: u64) {
        self.live.retain(|(i, _, _)| *i != id);
    }
}

fn remove(path: &Path, dir: bool) {
    let _ = if dir {
        fs::remove_dir_all(path)
    } else {
        fs::remove_file(path)
    };
}

/// A temporary file or directory: removed when dropped unless kept.
struct Temp {
    id: u64,
    path: PathBuf,
    dir: bool,
    keep: bool,
}

impl Temp {
    /// A new temporary file in `dir` for a target named `name`; created
    /// private (0600) when it will take an existing file's permissions.
    fn file(dir: &Path, name: &OsStr, private: bool) -> io::Result<(Temp, File)> {
        let mut reg = registry();
        let path = dir.join(temp_name(name));
        let id = reg.add(path.clone(), false);
        let mut o = OpenOptions::new();
        o.write(true).create_new(true);
        #[cfg(unix)]
        if private {
            use std::os::unix::fs::OpenOptionsExt;
            o.mode(0o600);
        }
        #[cfg(not(unix))]
        let _ = private;
        match o.open(&path) {
            Ok(f) => Ok((
                Temp {
                    id,
                    path,
                    dir: false,
                    keep: false,
                },
                f,
            )),
            Err(e) => {
                reg.forget(id);
                Err(e)
            }
        }
    }

    /// A new temporary directory in `parent` for a target named `name`.
    fn dir(parent: &Path, name: &OsStr) -> io::Result<Temp> {
        let mut reg = registry();
        let path = parent.join(temp_name(name));
        let id = reg.add(path.clone(), true);
        match fs::create_dir(&path) {
            Ok(()) => Ok(Temp {
                id,
                path,
                dir: true,
                keep: false,
            }),
            Err(e) => {
                reg.forget(id);
                Err(e)
            }
        }
    }
}

impl Drop for Temp {
    fn drop(&mut self) {
        let mut reg = registry();
        if !self.keep {
            remove(&self.path, self.dir);
        }
        reg.forget(self.id);
    }
}

/// `.NAME.foon-tmp-PID-START-N`.
fn temp_name(target: &OsStr) -> OsString {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let name = target.to_string_lossy();
    let mut end = name.len().min(NAME_KEEP);
    while !name.is_char_boundary(end) {
        end -= 1;
    }
    let (pid, start) = me();
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    format!(".{}{MARK}{pid}-{start}-{n}", &name[..end]).into()
}

/// Whether `name` is one of our temporary files or directories (of any
/// process).
pub fn is_temporary(name: &str) -> bool {
    owner(name).is_some()
}

/// The process and start time a temporary name records, if it is ours.
fn owner(name: &str) -> Option<(u32, u64)> {
    if !name.starts_with('.') {
        return None;
    }
    let rest = &name[name.rfind(MARK)? + MARK.len()..];
    let mut parts = rest.split('-');
    let pid = parts.next()?.parse().ok()?;
    let start = parts.next()?.parse().ok()?;
    parts.next()?.parse::<u64>().ok()?;
    parts.next().is_none().then_some((pid, start))
}

/// This process: its id and its start time.
fn me() -> (u32, u64) {
    static ME: OnceLock<(u32, u64)> = OnceLock::new();
    *ME.get_or_init(|| {
        let pid = std::process::id();
        (pid, start_time(pid).unwrap_or(0))
    })
}

/// A process's start time (clock ticks after boot), from `/proc`.
fn start_time(pid: u32) -> Option<u64> {
    let stat = fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    // The name (field 2) is in parentheses and may hold anything.
    let rest = &stat[stat.rfind(')')? + 1..];
    rest.split_whitespace().nth(19)?.parse().ok()
}

/// Whether the process that named a temporary file may still be writing it.
fn alive(pid: u32, start: u64) -> bool {
    if Path::new("/proc/self/stat").exists() {
        return match start_time(pid) {
            Some(s) => start == 0 || s == start,
            None => false,
        };
    }
    #[cfg(unix)]
    {
        // SAFETY: signal 0 only asks whether the process exists.
        let r = unsafe { libc::kill(pid as libc::pid_t, 0) };
        r == 0 || io::Error::last_os_error().raw_os_error() == Some(libc::EPERM)
    }
    #[cfg(not(unix))]
    {
        let _ = pid;
        true
    }
}

/// Removes the temporary files and directories in `dir` whose process is
/// gone; each directory once per process.
fn clean_stale(dir: &Path) {
    static CLEANED: Mutex<Option<HashSet<PathBuf>>> = Mutex::new(None);
    {
        let mut seen = CLEANED.lock().unwrap_or_else(|e| e.into_inner());
        if !seen
            .get_or_insert_with(HashSet::new)
            .insert(dir.to_path_buf())
        {
            return;
        }
    }
    let Ok(entries) = fs::read_dir(dir) else {
        return;
    };
    let me = me();
    for e in entries.flatten() {
        let name = e.file_name();
        let Some((pid, start)) = name.to_str().and_then(owner) else {
            continue;
        };
        if (pid, start) == me || alive(pid, start) {
            continue;
        }
        let is_dir = e.file_type().is_ok_and(|t| t.is_dir());
        remove(&e.path(), is_dir);
    }
}

// ---------------------------------------------------------------------------
// One file.

/// A temporary file written whole, waiting for its rename.
struct Prepared {
    temp: Temp,
    target: PathBuf,
    shown: String,
}

/// The descriptor of this process that `path` names, through its chain of
/// symlinks: `/dev/stdout` and `/dev/stderr`, `/dev/fd/N`, and
/// `/proc/self/fd/N` (also `/proc/thread-self/…` and `/proc/PID/…` with
/// our PID), as Linux spells them.
fn own_descriptor(path: &Path) -> Option<i32> {
    let mut p = path.to_path_buf();
    for _ in 0..MAX_LINKS {
        if let Some(fd) = descriptor_name(&p) {
            return Some(fd);
        }
        if !fs::symlink_metadata(&p).ok()?.file_type().is_symlink() {
            return None;
        }
        let to = fs::read_link(&p).ok()?;
        p = match p.parent() {
            Some(dir) if to.is_relative() => dir.join(to),
            _ => to,
        };
    }
    None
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
fn dup_descriptor(fd: i32) -> io::Result<File> {
    // SAFETY: `dup` of any number is sound: it fails with EBADF for a
    // descriptor not open, and otherwise returns a new one that only the
    // `OwnedFd` made here owns.
    let new = unsafe { libc::dup(fd) };
    if new < 0 {
        return Err(io::Error::last_os_error());
    }
    // SAFETY: `new` is an open descriptor that nothing else owns.
    Ok(File::from(unsafe {
        <std::os::fd::OwnedFd as std::os::fd::FromRawFd>::from_raw_fd(new)
    }))
}

#[cfg(not(unix))]
fn dup_descriptor(_: i32) -> io::Result<File> {
    Err(io::Error::other("no file descriptors here"))
}

/// The file a path names, symlinks followed (a dangling one names the file
/// it would point to).
fn resolve(path: &Path) -> io::Result<PathBuf> {
    let mut p = path.to_path_buf();
    for _ in 0..MAX_LINKS {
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

/// Writes `bytes` to a temporary file beside `path`'s target.
fn prepare(path: &Path, bytes: &[u8], stop: &dyn Fn() -> bool) -> Result<Prepared> {
    let shown = path.display().to_string();
    let target = resolve(path).map_err(|e| Error::io(&shown, e))?;
    prepare_at(shown, target, bytes, stop)
}

/// [`prepare`] of a target already resolved (`shown` is the path as given).
fn prepare_at(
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
    clean_stale(dir);
    let existing = fs::metadata(&target).ok().filter(|m| m.is_file());
    let (temp, mut f) = Temp::file(dir, name, existing.is_some()).map_err(io_err)?;
    write_chunks(&mut f, bytes, stop, &shown)?;
    if let Some(m) = &existing {
        f.set_permissions(m.permissions()).map_err(io_err)?;
    }
    f.sync_all().map_err(io_err)?;
    Ok(Prepared {
        temp,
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

/// Renames every prepared file over its target, with the registry held so
/// that Ctrl-C comes before the first rename or after the last.
fn commit_all(mut prepared: Vec<Prepared>) -> Result<()> {
    let mut reg = registry();
    for p in &mut prepared {
        fs::rename(&p.temp.path, &p.target).map_err(|e| Error::io(&p.shown, e))?;
        p.temp.keep = true;
        reg.forget(p.temp.id);
    }
    drop(reg);
    Ok(())
}

// ---------------------------------------------------------------------------
// Files together: a directory swapped.

/// An entry of the old directory that the new one must hold too.
enum Carry {
    Link(OsString),
    Symlink(OsString, PathBuf),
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
    let name = dir.file_name().expect("a directory with a name");
    // A parent we may not write to: the files go into `dir` one by one.
    let Ok(mut new) = Temp::dir(parent, name) else {
        return Ok(None);
    };
    if let Some(m) = meta {
        fs::set_permissions(&new.path, m.permissions()).map_err(io_err)?;
    }
    for (file, bytes) in files {
        if stop() {
            return Err(nothing_written());
        }
        let shown = dir.join(file).display().to_string();
        let old = meta.and_then(|_| fs::metadata(dir.join(file)).ok());
        let mut f = {
            let _reg = registry();
            File::create_new(new.path.join(file)).map_err(|e| Error::io(&shown, e))?
        };
        write_chunks(&mut f, bytes, stop, &shown)?;
        if let Some(m) = old {
            f.set_permissions(m.permissions())
                .map_err(|e| Error::io(&shown, e))?;
        }
        f.sync_all().map_err(|e| Error::io(&shown, e))?;
    }
    for c in carry {
        let _reg = registry();
        let made = match c {
            Carry::Link(n) => fs::hard_link(dir.join(n), new.path.join(n)),
            Carry::Symlink(n, to) => symlink(to, &new.path.join(n)),
        };
        if made.is_err() {
            // Another file system, or one without hard links: no swap.
            return Ok(None);
        }
    }
    sync_dir(&new.path);
    if stop() {
        return Err(nothing_written());
    }
    let reg = registry();
    if meta.is_some() {
        match exchange(&new.path, dir) {
            Ok(()) => {}
            Err(e) if cannot_exchange(&e) => return Ok(None),
            Err(e) => return Err(io_err(e)),
        }
        // `new` now names the old directory, removed when dropped.
    } else {
        fs::rename(&new.path, dir).map_err(io_err)?;
        new.keep = true;
    }
    drop(reg);
    sync_dir(parent);
    drop(new);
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
    use std::ffi::CString;
    use std::os::unix::ffi::OsStrExt;
    let a = CString::new(a.as_os_str().as_bytes())?;
    let b = CString::new(b.as_os_str().as_bytes())?;
    // SAFETY: two valid C strings; the call only renames.
    let r = unsafe {
        libc::syscall(
            libc::SYS_renameat2,
            libc::AT_FDCWD,
            a.as_ptr(),
            libc::AT_FDCWD,
            b.as_ptr(),
            libc::RENAME_EXCHANGE,
        )
    };
    if r == 0 {
        Ok(())
    } else {
        Err(io::Error::last_os_error())
    }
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
    fn temporary_names_record_their_process() {
        let n = temp_name(OsStr::new("FOON.txt"));
        let n = n.to_str().unwrap();
        assert!(n.starts_with(".FOON.txt.foon-tmp-"), "{n}");
        assert_eq!(owner(n), Some(me()));
        assert_eq!(owner("FOON.txt"), None);
        assert_eq!(owner(".a.foon-tmp-12-x-1"), None);
        let long = "é".repeat(200);
        let n = temp_name(OsStr::new(&long));
        assert!(n.len() < 130, "{}", n.len());
    }

    #[test]
    fn stale_temporaries_of_dead_processes_are_removed_and_live_ones_kept() {
        let d = tempfile::tempdir().unwrap();
        let (pid, start) = me();
        // No process has pid 2^22 + 1 (above Linux's maximum).
        let dead = format!(".out.txt{MARK}{}-5-0", (1u32 << 22) + 1);
        let reused = format!(".out.txt{MARK}{pid}-{}-0", start + 1);
        let live = format!(".out.txt{MARK}{pid}-{start}-999");
        for n in [&dead, &reused, &live] {
            fs::write(d.path().join(n), "partial").unwrap();
        }
        fs::create_dir(d.path().join(format!(".g{MARK}{}-5-1", (1u32 << 22) + 1))).unwrap();
        write_atomic(&d.path().join("out.txt"), b"new").unwrap();
        let mut want = vec![live.clone(), "out.txt".to_string()];
        if start == 0 {
            // Without /proc the start time is unknown: a live pid is kept.
            want.push(reused.clone());
        }
        want.sort();
        assert_eq!(names(d.path()), want);
    }

    #[cfg(unix)]
    #[test]
    fn an_existing_file_keeps_its_mode_and_a_symlink_is_written_through() {
        use std::os::unix::fs::PermissionsExt;
        let d = tempfile::tempdir().unwrap();
        let target = d.path().join("real.txt");
        fs::write(&target, "old").unwrap();
        fs::set_permissions(&target, fs::Permissions::from_mode(0o600)).unwrap();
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
        assert_eq!(mode, 0o600);
        assert_eq!(names(d.path()), ["link.txt", "real.txt"]);
    }

    #[cfg(unix)]
    #[test]
    fn a_fifo_is_written_into_not_replaced() {
        use std::os::unix::fs::FileTypeExt;
        let d = tempfile::tempdir().unwrap();
        let fifo = d.path().join("pipe");
        let c = std::ffi::CString::new(fifo.to_str().unwrap()).unwrap();
        // SAFETY: `c` is a valid NUL-terminated path.
        assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0);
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
