//! Counter-plays: when the controller loses, nature's strategy that defeats every
//! controller, on the discrete states that a play can reach from the initial state
//! when nature follows it (the controller may do anything it can).

use super::game::Game;
use super::strategy::{Strategy, nature_strategy};

/// Nature's counter-strategy on the states reachable under it.
pub fn counter_play(game: &Game) -> Strategy {
    nature_strategy(game)
}
