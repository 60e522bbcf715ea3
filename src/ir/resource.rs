//! Resources in the ground model (docs/resources.md): DDL.3's `RenewableResource
//! T(capacity)` and `ConsumableResource T(min, max[, initial])` components, and the
//! uses a synchronization body makes of them — `REQUIREMENT(?amount)` tokens, which
//! hold part of a renewable resource's capacity while they last, and
//! `PRODUCTION(?amount)` / `CONSUMPTION(?amount)` tokens, which raise or lower a
//! consumable resource's level when they end (PLATINUm's reservoir semantics).
//!
//! The uses of a body are numbered after its targets: in
//! [`SyncBody::use_relations`](super::SyncBody), token `targets.len() + 1 + j` is
//! `uses[j]` (token 0 is the trigger, `i` is `targets[i - 1]`), so that the bodies'
//! own relations, which every state-variable stage reads, never name a use.

use crate::source::Origin;
use serde::{Deserialize, Serialize};

pub type ResId = usize;

/// A resource timeline of the domain.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Resource {
    pub component: String,
    pub timeline: String,
    /// The component's type name.
    pub type_name: String,
    pub kind: ResourceKind,
    pub origin: Origin,
}

impl Resource {
    pub fn qualified_name(&self) -> String {
        format!("{}.{}", self.component, self.timeline)
    }

    /// Whether `name` (`Component.timeline`, the component or the timeline) names it.
    pub fn named(&self, name: &str) -> bool {
        self.qualified_name() == name || self.component == name || self.timeline == name
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ResourceKind {
    /// At most `capacity` in use at any instant.
    Renewable { capacity: i64 },
    /// A level that starts at `initial` and must stay within `[min, max]`.
    Consumable { min: i64, max: i64, initial: i64 },
}

/// What a resource token does.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum UseKind {
    Requirement,
    Production,
    Consumption,
}

impl UseKind {
    pub const ALL: [UseKind; 3] = [UseKind::Requirement, UseKind::Production, UseKind::Consumption];

    /// The pseudo-value's name in DDL.3.
    pub fn name(self) -> &'static str {
        match self {
            UseKind::Requirement => "REQUIREMENT",
            UseKind::Production => "PRODUCTION",
            UseKind::Consumption => "CONSUMPTION",
        }
    }

    pub fn from_name(name: &str) -> Option<UseKind> {
        UseKind::ALL.into_iter().find(|k| k.name() == name)
    }

    /// Whether a resource of `kind` takes this use.
    pub fn fits(self, kind: ResourceKind) -> bool {
        matches!(
            (self, kind),
            (UseKind::Requirement, ResourceKind::Renewable { .. })
                | (UseKind::Production | UseKind::Consumption, ResourceKind::Consumable { .. })
        )
    }
}

/// `cd1 <!> Res.tl.REQUIREMENT(?amount = 3);` in a synchronization body.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct ResourceUse {
    pub var: String,
    pub resource: ResId,
    pub kind: UseKind,
    /// The amount as written: a constant or a variable of the body (bound by a
    /// binding, the body's constraints or a parameter type: `sema` checks it is bounded).
    pub amount: Amount,
    pub origin: Origin,
}

/// The amount of a use: `REQUIREMENT(3)`, `REQUIREMENT(?a = 3)` or `REQUIREMENT(?a)`.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Amount {
    Const(i64),
    Var { name: String, binding: Option<i64> },
}
