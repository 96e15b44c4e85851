//! Which FOON a tree was judged against, and how many of the labels it
//! names that FOON has no object of (`Dataset::reference` finds them; the
//! commands warn through `emit::reference`).

/// What a FOON is checked against, and how much of it the FOON knows.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Reference {
    /// The FOON's name (a file, a folder, or "the embedded example").
    pub foon: String,
    /// Whether it is the embedded example.
    pub example: bool,
    /// Distinct labels named (up to spelling).
    pub labels: usize,
    /// Those the FOON has no object of, in order of first mention.
    pub unknown: Vec<String>,
}
