//! Semantic similarity of words and multi-word labels, from pre-trained word
//! vectors (GloVe 6B, 50 dimensions): the model ([`vectors`]) and how labels
//! such as `green pepper` or `tomatoes` are compared with it ([`phrase`]).
//! The compact subset the repository ships is embedded, so a fresh clone
//! needs nothing else; the full model is read from a path at run time, as
//! GloVe's text or as a table compiled from it ([`vector_table`]) that is
//! looked up without being read whole.

pub mod category;
pub mod phrase;
pub mod vector_table;
pub mod vectors;

pub use phrase::Similarity;
pub use vectors::WordVectors;
