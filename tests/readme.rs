//! Every `foon` command in the README's `sh` blocks runs as written from the
//! project root: exit status 0, or 1 where its comment says "exit 1", and
//! never an error of bad input (status 2) or a panic.

use std::path::Path;
use std::process::Command;

/// The `foon …` lines of the README's ```sh blocks, comments kept.
fn readme_commands() -> Vec<String> {
    let readme = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md"))
        .expect("README.md reads");
    let mut commands = Vec::new();
    let mut in_sh = false;
    for line in readme.lines() {
        if line.starts_with("```") {
            in_sh = !in_sh && line.trim() == "```sh";
            continue;
        }
        if in_sh && line.starts_with("foon ") {
            commands.push(line.to_string());
        }
    }
    commands
}

#[test]
#[cfg_attr(
    not(foon_data),
    ignore = "needs FOON_DATA (the README's examples use ../shared)"
)]
fn every_readme_command_runs_as_written() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    assert!(
        root.join("../shared/foon/FOON.txt").is_file(),
        "the README's examples read ../shared beside the project"
    );
    let bin_dir = Path::new(env!("CARGO_BIN_EXE_foon")).parent().unwrap();
    let path = format!(
        "{}:{}",
        bin_dir.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let commands = readme_commands();
    assert!(commands.len() >= 10, "the README's tour: {commands:?}");
    for command in &commands {
        let want = if command.contains("exit 1") { 1 } else { 0 };
        let out = Command::new("sh")
            .arg("-c")
            .arg(command)
            .current_dir(root)
            .env("PATH", &path)
            .output()
            .expect("sh runs");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(
            out.status.code(),
            Some(want),
            "{command}\nexited {:?}; standard error:\n{stderr}",
            out.status.code()
        );
        assert!(!stderr.contains("panicked"), "{command}: {stderr}");
    }
}
