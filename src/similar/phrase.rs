//! Labels compared by meaning. A label is split into words; each word is
//! taken in the form the model knows, preferring the singular (`tomatoes` →
//! `tomato`, `berries` → `berry`), so plural and singular meet. The last
//! word is the head noun (`pepper` in `green pepper`), the others modify it.
//! Two labels that are the same once singular score 1; otherwise the score
//! is the cosine of the heads blended with the cosine of the whole labels
//! (the mean of their words), so `olive oil` is close to `oil` and `green
//! pepper` closer to `red pepper` than to `green tea`.

use crate::similar::vectors::{WordVectors, cosine};

/// Weight of the head nouns' cosine; the rest goes to the whole labels'.
pub const HEAD_WEIGHT: f32 = 0.5;

/// A label prepared for comparison: its words (singular where the model
/// knows the singular) and its vectors.
#[derive(Clone, Debug)]
pub struct Phrase {
    /// The words, singular where the model knows them so.
    pub words: Vec<String>,
    head: Option<Vec<f32>>,
    mean: Option<Vec<f32>>,
}

impl Phrase {
    /// The label's words joined by spaces: equal for labels that differ only
    /// in case, punctuation or number.
    pub fn key(&self) -> String {
        self.words.join(" ")
    }

    /// Whether the model knows at least one of its words.
    pub fn known(&self) -> bool {
        self.mean.is_some()
    }
}

/// Compares labels with one model.
#[derive(Clone, Debug)]
pub struct Similarity {
    /// The word vectors.
    pub vectors: WordVectors,
}

impl Similarity {
    /// Compares with `vectors`.
    pub fn new(vectors: WordVectors) -> Similarity {
        Similarity { vectors }
    }

    /// The singular of a word where the model knows it, else the word.
    pub fn singular(&self, word: &str) -> String {
        let m = &self.vectors;
        let candidates = [
            word.strip_suffix("ies").map(|s| format!("{s}y")),
            word.strip_suffix("oes").map(|s| format!("{s}o")),
            word.strip_suffix("ves").map(|s| format!("{s}f")),
            word.strip_suffix("ves").map(|s| format!("{s}fe")),
            ["ches", "shes", "sses", "xes"]
                .iter()
                .find(|e| word.ends_with(*e))
                .map(|_| word[..word.len() - 2].to_string()),
            word.strip_suffix('s')
                .filter(|s| !s.ends_with('s') && s.len() > 1)
                .map(str::to_string),
        ];
        if let Some(c) = candidates.into_iter().flatten().find(|c| m.knows(c)) {
            return c;
        }
        word.to_string()
    }

    /// A label split into words and looked up.
    pub fn phrase(&self, label: &str) -> Phrase {
        let words: Vec<String> = label
            .to_lowercase()
            .split(|c: char| !c.is_alphanumeric() && c != '\'')
            .filter(|w| !w.is_empty())
            .map(|w| self.singular(w))
            .collect();
        let dims = self.vectors.dims();
        let mut mean = vec![0f32; dims];
        let mut n = 0;
        for w in &words {
            if let Some(v) = self.vectors.get(w) {
                mean.iter_mut().zip(v.iter()).for_each(|(m, x)| *m += x);
                n += 1;
            }
        }
        let mean = (n > 0).then(|| unit(mean));
        let head = words
            .iter()
            .rev()
            .find_map(|w| self.vectors.get(w))
            .map(std::borrow::Cow::into_owned);
        Phrase { words, head, mean }
    }

    /// How alike two prepared labels are: 1 when equal once singular, 0
    /// when the model knows neither, else the blend of head and whole.
    pub fn score(&self, a: &Phrase, b: &Phrase) -> f32 {
        // `cornstarch` and `corn starch` are one word written two ways.
        if a.words == b.words
            || (a.words.len() != b.words.len() && a.words.concat() == b.words.concat())
        {
            return 1.0;
        }
        match (&a.head, &b.head, &a.mean, &b.mean) {
            (Some(ha), Some(hb), Some(ma), Some(mb)) => {
                let s = HEAD_WEIGHT * cosine(ha, hb) + (1.0 - HEAD_WEIGHT) * cosine(ma, mb);
                // Short of equal, never 1: equal labels alone are exact.
                s.clamp(0.0, 0.999)
            }
            _ => 0.0,
        }
    }

    /// [`Similarity::score`] of two labels as written.
    pub fn of(&self, a: &str, b: &str) -> f32 {
        self.score(&self.phrase(a), &self.phrase(b))
    }
}

fn unit(mut v: Vec<f32>) -> Vec<f32> {
    let n = v.iter().map(|x| x * x).sum::<f32>().sqrt();
    if n > 0.0 {
        v.iter_mut().for_each(|x| *x /= n);
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sim() -> Similarity {
        Similarity::new(WordVectors::embedded())
    }

    #[test]
    fn plural_and_singular_meet() {
        let s = sim();
        assert_eq!(s.phrase("Tomatoes").key(), "tomato");
        assert_eq!(s.phrase("cherries").key(), "cherry");
        assert_eq!(s.phrase("peaches").key(), "peach");
        assert_eq!(s.phrase("green peppers").key(), "green pepper");
        assert_eq!(s.phrase("hummus").key(), "hummus");
        assert_eq!(s.of("potatoes", "potato"), 1.0);
    }

    #[test]
    fn multi_word_labels_weigh_head_and_modifiers() {
        let s = sim();
        assert!(s.of("olive oil", "oil") > s.of("olive oil", "olive"));
        assert!(s.of("green pepper", "red pepper") > s.of("green pepper", "green tea"));
        assert!(s.of("zucchini", "cucumber") > s.of("zucchini", "flour"));
        assert_eq!(s.of("qwxzv", "onion"), 0.0);
    }
}
