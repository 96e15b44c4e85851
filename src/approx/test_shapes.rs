//! The objects and units the approx rules' unit tests build, written once.

use crate::approx::adapt::UnitSpec;
use crate::model::object::ObjectSpec;

pub(crate) fn obj(label: &str, ingredients: &[&str]) -> ObjectSpec {
    ObjectSpec {
        label: label.into(),
        states: Vec::new(),
        ingredients: ingredients.iter().map(|s| s.to_string()).collect(),
        container: None,
    }
}

pub(crate) fn unit(motion: &str, inputs: Vec<ObjectSpec>, outputs: Vec<ObjectSpec>) -> UnitSpec {
    UnitSpec {
        motion: motion.into(),
        inputs,
        outputs,
    }
}
