//! The lab's video links: each FOON-111 subgraph opens with comments
//! `# Source:<TAB>URL` naming the videos the recipe was annotated from. The
//! reader keeps them with the file they belong to ([`crate::Foon::links`]),
//! and the writer puts them back before the first unit from that file, beside
//! the `# source: FILE:LINE` provenance comments, so `merge` and `convert`
//! carry them through.

/// The comment that carries a video link: `# Source:<TAB>URL`. (Capital `S`
/// and no space after the colon: the provenance comment is `# source: `.)
pub const LINK_COMMENT: &str = "# Source:";

/// The link of a `# Source:` comment, trimmed; `None` for any other line or
/// an empty link.
pub fn parse_link_comment(line: &str) -> Option<&str> {
    let link = line.strip_prefix(LINK_COMMENT)?.trim();
    (!link.is_empty()).then_some(link)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn links_and_provenance_are_told_apart() {
        assert_eq!(
            parse_link_comment("# Source:\thttps://youtu.be/x "),
            Some("https://youtu.be/x")
        );
        assert_eq!(parse_link_comment("# source: a.txt:3"), None);
        assert_eq!(parse_link_comment("# Source:\t"), None);
    }
}
