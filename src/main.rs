//! The `foon` command; everything it does is in [`cli`].

mod cli;

/// Large tables on huge pages (`foon::HugePageAlloc`), and status 2 when an
/// allocation fails (`cli/alloc.rs`).
#[global_allocator]
static ALLOCATOR: cli::CommandAlloc = cli::CommandAlloc;

fn main() -> std::process::ExitCode {
    cli::main()
}
