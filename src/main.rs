//! The `foon` command; everything it does is in [`cli`].

mod cli;

/// Status 2 when an allocation fails (`cli/alloc.rs`).
#[global_allocator]
static ALLOCATOR: cli::CommandAlloc = cli::CommandAlloc;

fn main() -> std::process::ExitCode {
    cli::main()
}
