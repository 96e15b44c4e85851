//! Why a fault is still there after a repair: the repair leaves some faults
//! on purpose, and says which and why (`emit::repair_left` words it).

use crate::check::transitions::Implausible;
use crate::check::tree::{Detail, Fault};

/// Why the repair did not mend a fault.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Unmended {
    /// A change the FOON does not make: the repair does not rewrite the
    /// states or motions a tree writes, which would change the recipe.
    ChangeKept,
    /// A succession of motions the FOON does not show, kept likewise.
    SuccessionKept,
    /// An unknown motion the FOON's model does not place (the unit changes
    /// nothing, or no motion makes its changes, or several do alike).
    MotionNotPlaced,
    /// Every fix tried left it, or none applies.
    NoFix,
}

/// Why `f`, a fault of a repaired tree, was left.
pub fn why_left(f: &Fault) -> Unmended {
    match &f.detail {
        Detail::Change(Implausible::Succession { .. }) => Unmended::SuccessionKept,
        Detail::Change(_) => Unmended::ChangeKept,
        Detail::UnknownMotion(_) => Unmended::MotionNotPlaced,
        _ => Unmended::NoFix,
    }
}
