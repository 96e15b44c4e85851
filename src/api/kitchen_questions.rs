//! The kitchen's questions at the front door: [`Dataset::menu`],
//! [`Dataset::meal`], [`Dataset::shop`] and [`Dataset::human_steps`].

use super::Goal;
use crate::error::{Error, Result};
use crate::kitchen::human::HumanPlan;
use crate::kitchen::meal::MealRow;
use crate::kitchen::menu::{Dishes, Menu};
use crate::kitchen::shop::ShopList;
use crate::load::Dataset;
use crate::model::lists::SuccessRates;
use crate::model::object::{ObjId, ObjectSpec};
use crate::model::prices::Prices;
use crate::model::rates::Rates;
use crate::search::{Algorithm, Mode};

impl Dataset {
    /// The goal objects callers name, each once, in order; an empty list is
    /// a usage error.
    pub fn goals_of(&self, goals: &[Goal]) -> Result<Vec<(ObjId, ObjectSpec)>> {
        if goals.is_empty() {
            return Err(Error::Usage("no goal given".into()));
        }
        let mut out: Vec<(ObjId, ObjectSpec)> = Vec::with_capacity(goals.len());
        for g in goals {
            let (id, spec) = self.goal(g)?;
            if !out.iter().any(|(o, _)| *o == id) {
                out.push((id, spec));
            }
        }
        Ok(out)
    }

    /// Every dish the kitchen can make, with its optimal tree's size and
    /// success probability, and the dishes it cannot make, with their
    /// fewest additions.
    pub fn menu(&self, dishes: Dishes) -> Menu {
        self.menu_watched(dishes, &mut |_, _, _| {})
    }

    /// [`Dataset::menu`], telling `progress` before each dish how many are
    /// done, of how many, and which is next (for a progress bar).
    pub fn menu_watched(
        &self,
        dishes: Dishes,
        progress: &mut dyn FnMut(usize, usize, &str),
    ) -> Menu {
        crate::kitchen::menu::menu(
            &self.problem,
            &self.goals,
            dishes,
            &self.lists.utensils,
            progress,
        )
    }

    /// One tree that makes every goal, a unit shared by two dishes counted
    /// once, by any algorithm in sound mode (`Mode::Paper` is a usage
    /// error: the paper's algorithms search for one goal), with each goal's
    /// own tree size beside it.
    pub fn meal(&self, goals: &[Goal], algorithm: Algorithm, mode: Mode) -> Result<MealRow> {
        if mode == Mode::Paper {
            return Err(Error::Usage(
                "the paper's algorithms take one goal; a meal is searched in sound mode".into(),
            ));
        }
        self.settings(&[algorithm], mode)?;
        let goals = self.goals_of(goals)?;
        Ok(crate::kitchen::meal::run(
            &self.problem,
            &goals,
            algorithm,
            self.costs.as_ref(),
        ))
    }

    /// The cheapest objects to add to the kitchen so that every goal can be
    /// made (the fewest, with `Prices::default()`), and the tree that uses
    /// them.
    pub fn shop(&self, goals: &[Goal], prices: &Prices) -> Result<ShopList> {
        let goals = self.goals_of(goals)?;
        Ok(crate::kitchen::shop::run(&self.problem, &goals, prices))
    }

    /// The robot's and a human's success rates of every unit: a human's
    /// from the unit's own motion line, else `human` (a motion list), else
    /// 1.
    pub fn rates(&self, human: Option<&SuccessRates>) -> Rates {
        Rates::of(&self.problem, human)
    }

    /// For every budget M from 0 to `max_human`, the tree for every goal
    /// and the at most M of its units handed to a person that maximise the
    /// probability that every step succeeds.
    pub fn human_steps(
        &self,
        goals: &[Goal],
        rates: &Rates,
        max_human: usize,
    ) -> Result<HumanPlan> {
        let goals = self.goals_of(goals)?;
        Ok(crate::kitchen::human::run(
            &self.problem,
            &goals,
            rates,
            max_human,
        ))
    }
}

/// Reads a prices (or effort) file for [`Dataset::shop`]
/// (`WHAT<TAB>price` per line; see `crate::format::prices`).
pub fn read_prices(input: &crate::Input) -> Result<Prices> {
    let text = input.read_small(crate::load::input::Small::Prices, None)?;
    crate::format::read_prices_str(&text, &input.name())
}

/// Reads a human's success rates per motion (`motion<TAB>rate` per line,
/// the form of `motion.txt`) for [`Dataset::rates`].
pub fn read_human_rates(input: &crate::Input) -> Result<SuccessRates> {
    let text = input.read_small(crate::load::input::Small::HumanRates, None)?;
    crate::format::read_motions_str(&text, &input.name())
}
