//! The `foon` command; everything it does is in [`cli`].

mod cli;

/// Large tables on huge pages (`foon::HugePageAlloc`).
#[global_allocator]
static ALLOCATOR: foon::HugePageAlloc = foon::HugePageAlloc;

fn main() -> std::process::ExitCode {
    cli::main()
}
