//! The syntax tree of UPPAAL declarations, labels and queries, with byte spans.

/// A byte range in the file being read.
pub type Sp = (usize, usize);

#[derive(Clone, Debug, PartialEq)]
pub enum Expr {
    Int(i64, Sp),
    Bool(bool, Sp),
    Name(String, Sp),
    Index(Box<Expr>, Box<Expr>, Sp),
    /// `P.l` (location of a process, or field of a process)
    Field(Box<Expr>, String, Sp),
    Call(String, Vec<Expr>, Sp),
    Unary(UnOp, Box<Expr>, Sp),
    Binary(BinOp, Box<Expr>, Box<Expr>, Sp),
    Cond(Box<Expr>, Box<Expr>, Box<Expr>, Sp),
    /// `lhs op rhs` with `op` one of `=`, `:=`, `+=`, ... (`None` is plain assignment).
    Assign(Option<BinOp>, Box<Expr>, Box<Expr>, Sp),
    /// `++e` / `e++` (`+1`) and `--e` / `e--` (`-1`); `bool` is true when prefix.
    Step(i64, bool, Box<Expr>, Sp),
    /// `forall (i : T) e`, `exists (i : T) e`, `sum (i : T) e`
    Quant(Quant, String, Box<Type>, Box<Expr>, Sp),
    /// `x'`, a clock's rate (UPPAAL SMC's): only in an invariant's conjunct `x' == e`,
    /// which the symbolic semantics ignores ([`without_rates`]).
    Rate(Box<Expr>, Sp),
}

/// An invariant without its rate conjuncts (`x' == e`, for statistical model
/// checking only); `None` when nothing else is left.
pub fn without_rates(e: Expr) -> Option<Expr> {
    match e {
        Expr::Binary(BinOp::And, a, b, sp) => match (without_rates(*a), without_rates(*b)) {
            (Some(a), Some(b)) => Some(Expr::Binary(BinOp::And, Box::new(a), Box::new(b), sp)),
            (a, b) => a.or(b),
        },
        e if e.has_rate() => None,
        e => Some(e),
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quant {
    Forall,
    Exists,
    Sum,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UnOp {
    Neg,
    Not,
    Plus,
    /// `~e`, the bitwise complement (`-e - 1`).
    BitNot,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
    Mod,
    And,
    Or,
    Imply,
    Lt,
    Le,
    Eq,
    Ne,
    Ge,
    Gt,
    Min,
    Max,
    BitAnd,
    BitOr,
    BitXor,
    Shl,
    Shr,
}

impl Expr {
    pub fn span(&self) -> Sp {
        match self {
            Expr::Int(_, s)
            | Expr::Bool(_, s)
            | Expr::Name(_, s)
            | Expr::Index(_, _, s)
            | Expr::Field(_, _, s)
            | Expr::Call(_, _, s)
            | Expr::Unary(_, _, s)
            | Expr::Binary(_, _, _, s)
            | Expr::Cond(_, _, _, s)
            | Expr::Assign(_, _, _, s)
            | Expr::Step(_, _, _, s)
            | Expr::Quant(_, _, _, _, s)
            | Expr::Rate(_, s) => *s,
        }
    }

    /// Whether a rate `x'` appears in the expression.
    pub fn has_rate(&self) -> bool {
        match self {
            Expr::Rate(..) => true,
            Expr::Unary(_, a, _) => a.has_rate(),
            Expr::Binary(_, a, b, _) => a.has_rate() || b.has_rate(),
            Expr::Cond(c, a, b, _) => c.has_rate() || a.has_rate() || b.has_rate(),
            _ => false,
        }
    }
}

/// A type as written: prefixes, the base and a range.
#[derive(Clone, Debug, PartialEq)]
pub struct Type {
    pub is_const: bool,
    pub base: Base,
    pub span: Sp,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Base {
    /// `int` or `int[lo,hi]`
    Int(Option<(Expr, Expr)>),
    Bool,
    Clock,
    /// `hybrid clock` (UPPAAL SMC's): its rates are for statistical model checking;
    /// the symbolic semantics does not read it.
    HybridClock,
    /// `chan`, with `urgent` and `broadcast`
    Chan {
        urgent: bool,
        broadcast: bool,
    },
    Void,
    /// A typedef's name.
    Named(String),
    /// `struct { int a; bool b[2]; ... }`: its fields in order.
    Struct(Vec<Field>),
    /// `scalar[N]`, a scalar set of `N` elements (UPPAAL's symmetric, unordered
    /// values: assigned, compared by `==`/`!=`, used as indices).
    Scalar(Box<Expr>),
}

/// A field of a `struct` type: its type, name and array sizes.
#[derive(Clone, Debug, PartialEq)]
pub struct Field {
    pub ty: Type,
    pub name: String,
    pub dims: Vec<Dim>,
    pub span: Sp,
}

/// A declared name with its array sizes (`a[3][N]`, `a[id_t]`) and initialiser.
#[derive(Clone, Debug, PartialEq)]
pub struct Declarator {
    pub name: String,
    pub dims: Vec<Dim>,
    pub init: Option<Init>,
    pub span: Sp,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Dim {
    Size(Expr),
    /// `[T]`: an array indexed by a bounded type.
    Type(Type),
}

#[derive(Clone, Debug, PartialEq)]
pub enum Init {
    Expr(Expr),
    List(Vec<Init>, Sp),
}

#[derive(Clone, Debug, PartialEq)]
pub struct Param {
    pub ty: Type,
    pub by_ref: bool,
    pub name: String,
    pub dims: Vec<Dim>,
    pub span: Sp,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Decl {
    Var {
        ty: Type,
        vars: Vec<Declarator>,
    },
    Typedef {
        ty: Type,
        name: String,
        span: Sp,
    },
    Func(Func),
    /// `P1 = T(args);`
    Instance {
        name: String,
        template: String,
        args: Vec<Expr>,
        span: Sp,
    },
    /// `system A, B;`
    System {
        names: Vec<(String, Sp)>,
        span: Sp,
    },
}

#[derive(Clone, Debug, PartialEq)]
pub struct Func {
    pub ret: Type,
    pub name: String,
    pub params: Vec<Param>,
    pub body: Vec<Stmt>,
    pub span: Sp,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Stmt {
    Local {
        ty: Type,
        vars: Vec<Declarator>,
    },
    Expr(Expr),
    Block(Vec<Stmt>),
    If(Expr, Box<Stmt>, Option<Box<Stmt>>, Sp),
    /// `for (init; cond; step) body`
    For(Option<Expr>, Option<Expr>, Option<Expr>, Box<Stmt>, Sp),
    /// `for (i : T) body`
    ForRange(String, Type, Box<Stmt>, Sp),
    While(Expr, Box<Stmt>, Sp),
    DoWhile(Box<Stmt>, Expr, Sp),
    Return(Option<Expr>, Sp),
    /// `break;` and `continue;` (run on the state only: `elab::compile`).
    Break(Sp),
    Continue(Sp),
    Empty,
}

/// A select binding `i : T` of an edge.
#[derive(Clone, Debug, PartialEq)]
pub struct Select {
    pub name: String,
    pub ty: Type,
    pub span: Sp,
}

/// A query: `control: A<> p`, `E<> p`, ... (`strategy S = ...` gives it a name).
#[derive(Clone, Debug, PartialEq)]
pub struct Query {
    pub control: bool,
    /// `control_t*(u, g):` (UPPAAL-TIGA's time-optimal query; `control` is true too).
    pub time: Option<TimeLimits>,
    pub kind: QueryKind,
    pub name: Option<String>,
    /// `... under S`: the query checked under the strategy `S` (its name and span).
    pub under: Option<(String, Sp)>,
    pub span: Sp,
}

/// The limits of `control_t*(u, g):`: `u` the time within which the game must be
/// won (evaluated once, a constant), `g` TIGA's per-state lower-bound heuristic.
#[derive(Clone, Debug, PartialEq)]
pub struct TimeLimits {
    pub bound: Option<Expr>,
    pub heuristic: Option<Expr>,
    /// The `control_t*(...)` prefix.
    pub span: Sp,
}

#[derive(Clone, Debug, PartialEq)]
pub enum QueryKind {
    /// `A<> p`
    Eventually(Expr),
    /// `A[] p`
    Always(Expr),
    /// `E<> p`
    Reachable(Expr),
    /// `E[] p`
    Possibly(Expr),
    /// `A[ p U q ]`
    Until(Expr, Expr),
    /// `A[ p W q ]`
    WeakUntil(Expr, Expr),
    /// A query of UPPAAL SMC (`simulate`, `Pr`, `E[...]`, a `minE`/`maxE` strategy):
    /// read, and answered "not supported by tgac" (E0826); what it is.
    Statistical(String),
}
