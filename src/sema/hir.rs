//! The resolved model (HIR) of a domain: every name replaced by an index, every
//! bound turned into an [`Interval`], every kind recognised. Built by
//! [`check_domain`](super::check_domain); read by the problem and plan checks and
//! grounded into [`crate::ir::Domain`] by [`lower_domain`](super::lower_domain).

use crate::ir::{Interval, RelationLibrary};
use crate::source::Span;
use serde::Serialize;

pub type ParTypeId = usize;
pub type CompTypeId = usize;

#[derive(Clone, Debug, Serialize)]
pub struct DomainHir {
    pub name: String,
    pub span: Span,
    pub origin: i64,
    pub horizon: i64,
    pub resolution: i64,
    pub par_types: Vec<ParTypeH>,
    pub comp_types: Vec<CompTypeH>,
    pub components: Vec<ComponentH>,
    pub syncs: Vec<SyncH>,
    /// The relations visible in the domain: the standard library and the user's.
    #[serde(skip)]
    pub library: RelationLibrary,
    /// Components declared with a type that does not exist (already an error): uses
    /// of them are not reported again.
    #[serde(skip)]
    pub unresolved_components: Vec<String>,
}

#[derive(Clone, Debug, Serialize)]
pub struct ParTypeH {
    pub name: String,
    pub kind: ParKind,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub enum ParKind {
    Numeric { lo: i64, hi: i64 },
    Enumeration(Vec<String>),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum CompKind {
    Singleton,
    SimpleGround,
    Renewable { capacity: i64 },
    Consumable { limits: [i64; 3] },
}

impl CompKind {
    pub fn is_resource(self) -> bool {
        matches!(self, CompKind::Renewable { .. } | CompKind::Consumable { .. })
    }
}

#[derive(Clone, Debug, Serialize)]
pub struct CompTypeH {
    pub name: String,
    pub kind: CompKind,
    pub values: Vec<ValueH>,
    pub span: Span,
    /// A transition of the type named a value that does not exist (already an
    /// error): the lints about successors say nothing of it, since the type's graph
    /// is not what its author wrote.
    #[serde(skip)]
    pub incomplete: bool,
}

impl CompTypeH {
    pub fn find_value(&self, name: &str) -> Option<usize> {
        self.values.iter().position(|v| v.name == name)
    }
}

#[derive(Clone, Debug, Serialize)]
pub struct ValueH {
    pub name: String,
    pub params: Vec<ParTypeId>,
    pub duration: Interval,
    /// Tagged `<u>` or named with a leading `_`.
    pub uncontrollable: bool,
    pub successors: Vec<usize>,
    /// The declaration in the type's value list.
    pub span: Span,
    /// The `VALUE ...` transition block, if any.
    pub transition: Option<Span>,
    /// Positions of the declared parameters whose type does not exist (already an
    /// error, E0202): they take any argument, so that nothing else is reported.
    #[serde(skip)]
    pub unknown_params: Vec<usize>,
}

impl ValueH {
    /// The type of each declared parameter (`None`: unknown, anything goes).
    pub fn arg_types(&self) -> Vec<Option<ParTypeId>> {
        let mut known = self.params.iter();
        let n = self.params.len() + self.unknown_params.len();
        (0..n)
            .map(|i| if self.unknown_params.contains(&i) { None } else { known.next().copied() })
            .collect()
    }
}

#[derive(Clone, Debug, Serialize)]
pub struct ComponentH {
    pub name: String,
    pub type_id: CompTypeId,
    pub timelines: Vec<TimelineH>,
    pub span: Span,
}

#[derive(Clone, Debug, Serialize)]
pub struct TimelineH {
    pub name: String,
    pub kind: String,
    pub labels: Vec<String>,
    /// Labelled `uncontrollable` or `external`.
    pub external: bool,
    pub span: Span,
}

/// A timeline of a component: (component, timeline) indices.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
pub struct TimelineRef {
    pub component: usize,
    pub timeline: usize,
}

#[derive(Clone, Debug, Serialize)]
pub struct SyncH {
    pub timeline: TimelineRef,
    /// `None` for a resource pseudo-value trigger (`PRODUCTION(?a)`, ...).
    pub value: Option<usize>,
    /// One per `VALUE trigger { ... }` block of the same trigger (alternatives).
    pub bodies: Vec<BodyH>,
    pub span: Span,
}

#[derive(Clone, Debug, Serialize)]
pub struct BodyH {
    /// The trigger's arguments in this body.
    pub trigger_args: Vec<crate::ir::ParamArg>,
    pub targets: Vec<TargetH>,
    pub relations: Vec<RelationH>,
    /// The parameter constraints of the body, in the IR's linear form.
    pub constraints: Vec<crate::ir::ParamConstraint>,
    pub span: Span,
}

#[derive(Clone, Debug, Serialize)]
pub struct TargetH {
    pub var: String,
    pub timeline: TimelineRef,
    /// `None` for resource pseudo-values (`REQUIREMENT`, `PRODUCTION`, `CONSUMPTION`).
    pub value: Option<usize>,
    /// The pseudo-value of a resource use.
    pub use_kind: Option<crate::ir::UseKind>,
    pub flag: Option<char>,
    /// The value's arguments as written.
    pub args: Vec<crate::ir::ParamArg>,
    pub span: Span,
}

/// A relation use with its tokens resolved (0 = trigger, i = target i-1).
#[derive(Clone, Debug, Serialize)]
pub struct RelationH {
    pub name: String,
    pub from: usize,
    pub to: Option<usize>,
    pub bounds: Vec<Interval>,
    pub span: Span,
}

impl DomainHir {
    pub fn find_par_type(&self, name: &str) -> Option<ParTypeId> {
        self.par_types.iter().position(|p| p.name == name)
    }

    pub fn find_component(&self, name: &str) -> Option<usize> {
        self.components.iter().position(|c| c.name == name)
    }

    /// `Component.timeline` to indices.
    pub fn find_timeline(&self, component: &str, timeline: &str) -> Option<TimelineRef> {
        let c = self.find_component(component)?;
        let t = self.components[c].timelines.iter().position(|t| t.name == timeline)?;
        Some(TimelineRef { component: c, timeline: t })
    }

    pub fn type_of(&self, tl: TimelineRef) -> &CompTypeH {
        &self.comp_types[self.components[tl.component].type_id]
    }

    pub fn timeline(&self, tl: TimelineRef) -> &TimelineH {
        &self.components[tl.component].timelines[tl.timeline]
    }

    pub fn qualified(&self, tl: TimelineRef) -> String {
        format!("{}.{}", self.components[tl.component].name, self.timeline(tl).name)
    }
}
