//! What a variant costs before it runs, read off its naga module.
//!
//! Per entry point, counting from its body through every function it calls:
//! - `image_loads`: `ImageLoad` expressions evaluated per invocation (= per pixel for the
//!   fullscreen passes) when every branch is taken and each loop runs its static trip count.
//!   An upper bound: sky pixels and the tap kernels' NaN taps return early on the GPU (the
//!   horizon and bitmask samples select instead, and load every texel).
//! - `expressions`: emitted (run-time) expressions evaluated under the same rules.
//! - `*_static`: the same expressions counted once each, ignoring loops.
//! - `spirv_words`: the SPIR-V naga writes for that entry point alone.
//!
//! Trip counts come from the shape naga's WGSL front end gives a `for` loop: the first
//! statement `if (i OP limit) {} else { break; }`, `i` a local variable with a constant
//! start (its initializer or a constant store before the loop), the continuing block adding
//! or subtracting a constant, and nothing else storing to `i`. A loop of any other shape
//! counts once and is reported in `unknown_loops`.

use std::collections::{HashMap, HashSet};

use naga::valid::ModuleInfo;
use naga::{BinaryOperator, Block, Expression, Function, Handle, LocalVariable, Module, Statement};
use serde::Serialize;

use crate::compose::Composed;
use crate::emit;
use crate::error::{Error, Result};

/// Trip counts above this are not believed (a bad analysis must not overflow the products).
const MAX_TRIPS: i64 = 1 << 20;

#[derive(Debug, Clone, Default, Serialize, PartialEq)]
pub struct EntryCost {
    pub entry_point: String,
    pub stage: String,
    pub image_loads: u64,
    pub image_loads_static: u64,
    pub expressions: u64,
    pub expressions_static: u64,
    pub unknown_loops: u32,
    pub spirv_words: usize,
}

/// Every entry point's cost, in module order.
pub fn entry_costs(c: &Composed) -> Result<Vec<EntryCost>> {
    module_entry_costs(&c.module, &c.info, &c.name)
}

/// [`entry_costs`] of any validated module; `name` is only for error messages.
pub fn module_entry_costs(module: &Module, info: &ModuleInfo, name: &str) -> Result<Vec<EntryCost>> {
    module
        .entry_points
        .iter()
        .map(|ep| {
            let mut walk = Walk { module, cost: EntryCost::default(), seen: HashSet::new() };
            walk.function(&ep.function, None, 1);
            let mut cost = walk.cost;
            cost.entry_point = ep.name.clone();
            cost.stage = emit::layout::stage_name(ep.stage).to_owned();
            cost.spirv_words = spirv_words(module, info, name, ep.stage, &ep.name)?;
            Ok(cost)
        })
        .collect()
}

/// SPIR-V words for one entry point, with the options `emit` uses for the .spv file.
fn spirv_words(
    module: &Module,
    info: &ModuleInfo,
    name: &str,
    stage: naga::ShaderStage,
    entry_point: &str,
) -> Result<usize> {
    let defaults = emit::spirv::Options::default();
    let options = naga::back::spv::Options {
        lang_version: defaults.lang_version,
        flags: defaults.flags,
        fake_missing_bindings: true,
        ..Default::default()
    };
    let pipeline = naga::back::spv::PipelineOptions { shader_stage: stage, entry_point: entry_point.to_owned() };
    naga::back::spv::write_vec(module, info, &options, Some(&pipeline))
        .map(|words| words.len())
        .map_err(|e| Error::Backend { variant: name.to_owned(), target: "spirv", message: e.to_string() })
}

struct Walk<'m> {
    module: &'m Module,
    cost: EntryCost,
    /// Functions already counted for the `_static` figures.
    seen: HashSet<Handle<Function>>,
}

impl Walk<'_> {
    fn function(&mut self, f: &Function, handle: Option<Handle<Function>>, mult: u64) {
        let first_visit = handle.is_none_or(|h| self.seen.insert(h));
        let mut known = HashMap::new();
        self.block(f, &f.body, mult, first_visit, &mut known);
    }

    /// `known`: locals holding a known constant at this point of the block.
    fn block(
        &mut self,
        f: &Function,
        block: &Block,
        mult: u64,
        count_static: bool,
        known: &mut HashMap<Handle<LocalVariable>, i64>,
    ) {
        for stmt in block.iter() {
            match stmt {
                Statement::Emit(range) => {
                    for h in range.clone() {
                        let load = matches!(f.expressions[h], Expression::ImageLoad { .. }) as u64;
                        self.cost.expressions += mult;
                        self.cost.image_loads += load * mult;
                        if count_static {
                            self.cost.expressions_static += 1;
                            self.cost.image_loads_static += load;
                        }
                    }
                }
                Statement::Block(b) => self.block(f, b, mult, count_static, known),
                Statement::If { accept, reject, .. } => {
                    self.block(f, accept, mult, count_static, &mut known.clone());
                    self.block(f, reject, mult, count_static, &mut known.clone());
                    forget_stored(f, accept, known);
                    forget_stored(f, reject, known);
                }
                Statement::Switch { cases, .. } => {
                    for case in cases {
                        self.block(f, &case.body, mult, count_static, &mut known.clone());
                    }
                    for case in cases {
                        forget_stored(f, &case.body, known);
                    }
                }
                Statement::Loop { body, continuing, break_if } => {
                    let trips = match break_if {
                        None => trip_count(self.module, f, body, continuing, known),
                        Some(_) => None,
                    };
                    if trips.is_none() {
                        self.cost.unknown_loops += 1;
                    }
                    let inner = mult.saturating_mul(trips.unwrap_or(1));
                    forget_stored(f, body, known);
                    forget_stored(f, continuing, known);
                    self.block(f, body, inner, count_static, &mut known.clone());
                    self.block(f, continuing, inner, count_static, &mut known.clone());
                }
                Statement::Store { pointer, value } => {
                    if let Expression::LocalVariable(v) = f.expressions[*pointer] {
                        match const_int(self.module, f, *value) {
                            Some(c) => known.insert(v, c),
                            None => known.remove(&v),
                        };
                    }
                }
                Statement::Call { function, .. } => {
                    let callee = &self.module.functions[*function];
                    let first_visit = count_static && self.seen.insert(*function);
                    let mut callee_known = HashMap::new();
                    self.block(callee, &callee.body, mult, first_visit, &mut callee_known);
                }
                _ => {}
            }
        }
    }
}

/// Drops what `block` may store from `known`.
fn forget_stored(f: &Function, block: &Block, known: &mut HashMap<Handle<LocalVariable>, i64>) {
    for stmt in block.iter() {
        match stmt {
            Statement::Store { pointer, .. } => {
                if let Expression::LocalVariable(v) = f.expressions[*pointer] {
                    known.remove(&v);
                }
            }
            Statement::Block(b) => forget_stored(f, b, known),
            Statement::If { accept, reject, .. } => {
                forget_stored(f, accept, known);
                forget_stored(f, reject, known);
            }
            Statement::Switch { cases, .. } => cases.iter().for_each(|c| forget_stored(f, &c.body, known)),
            Statement::Loop { body, continuing, .. } => {
                forget_stored(f, body, known);
                forget_stored(f, continuing, known);
            }
            _ => {}
        }
    }
}

/// Whether anything in `block` stores to local `v`.
fn stores_to(f: &Function, block: &Block, v: Handle<LocalVariable>) -> bool {
    let mut known = HashMap::from([(v, 0)]);
    forget_stored(f, block, &mut known);
    known.is_empty()
}

/// A constant integer expression: a literal, a module constant or a zero value.
fn const_int(module: &Module, f: &Function, h: Handle<Expression>) -> Option<i64> {
    match f.expressions[h] {
        Expression::Constant(c) => global_const_int(module, module.constants[c].init),
        ref e => literal_int(e),
    }
}

fn global_const_int(module: &Module, h: Handle<Expression>) -> Option<i64> {
    match module.global_expressions[h] {
        Expression::Constant(c) => global_const_int(module, module.constants[c].init),
        ref e => literal_int(e),
    }
}

fn literal_int(e: &Expression) -> Option<i64> {
    use naga::Literal as L;
    match *e {
        Expression::Literal(L::I32(v)) => Some(v as i64),
        Expression::Literal(L::U32(v)) => Some(v as i64),
        Expression::Literal(L::I64(v)) => Some(v),
        Expression::Literal(L::U64(v)) => i64::try_from(v).ok(),
        Expression::Literal(L::AbstractInt(v)) => Some(v),
        Expression::ZeroValue(_) => Some(0),
        _ => None,
    }
}

/// The local variable `h` loads, if it is a plain load of one.
fn loaded_local(f: &Function, h: Handle<Expression>) -> Option<Handle<LocalVariable>> {
    match f.expressions[h] {
        Expression::Load { pointer } => match f.expressions[pointer] {
            Expression::LocalVariable(v) => Some(v),
            _ => None,
        },
        _ => None,
    }
}

/// The static trip count of a `for`-shaped loop (module docs), or None.
fn trip_count(
    module: &Module,
    f: &Function,
    body: &Block,
    continuing: &Block,
    known: &HashMap<Handle<LocalVariable>, i64>,
) -> Option<u64> {
    let mut stmts = body.iter().filter(|s| !matches!(s, Statement::Emit(_)));
    let Some(Statement::If { condition, accept, reject }) = stmts.next() else { return None };
    if !accept.is_empty() || reject.len() != 1 || !matches!(reject.iter().next(), Some(Statement::Break)) {
        return None;
    }
    let Expression::Binary { op, left, right } = f.expressions[*condition] else { return None };
    let v = loaded_local(f, left)?;
    let limit = const_int(module, f, right)?;
    let start = match known.get(&v) {
        Some(&c) => c,
        None => const_int(module, f, f.local_variables[v].init?)?,
    };
    // Exactly one store to v, in the continuing block: v = v +/- constant.
    let mut step = None;
    for stmt in continuing.iter() {
        match stmt {
            Statement::Emit(_) => {}
            Statement::Store { pointer, value } if matches!(f.expressions[*pointer], Expression::LocalVariable(p) if p == v) =>
            {
                if step.is_some() {
                    return None;
                }
                let Expression::Binary { op: step_op, left: l, right: r } = f.expressions[*value] else { return None };
                if loaded_local(f, l) != Some(v) {
                    return None;
                }
                let c = const_int(module, f, r)?;
                step = Some(match step_op {
                    BinaryOperator::Add => c,
                    BinaryOperator::Subtract => c.checked_neg()?,
                    _ => return None,
                });
            }
            other => {
                if stores_to(f, &Block::from_vec(vec![other.clone()]), v) {
                    return None;
                }
            }
        }
    }
    let step = step?;
    if stores_to(f, body, v) {
        return None;
    }
    // Iterations while `start + k * step OP limit` holds, for k = 0, 1, ..
    // span >= 0 is how far the counter may travel; stride > 0 how far it moves per trip.
    let (span, stride, inclusive) = match (op, step.signum()) {
        (BinaryOperator::Less, 1) => (limit.checked_sub(start)?, step, false),
        (BinaryOperator::LessEqual, 1) => (limit.checked_sub(start)?, step, true),
        (BinaryOperator::Greater, -1) => (start.checked_sub(limit)?, -step, false),
        (BinaryOperator::GreaterEqual, -1) => (start.checked_sub(limit)?, -step, true),
        _ => return None,
    };
    let trips = match (span < 0, inclusive) {
        (true, _) => 0,
        (false, false) => span / stride + (span % stride != 0) as i64,
        (false, true) => span / stride + 1,
    };
    (0..=MAX_TRIPS).contains(&trips).then_some(trips as u64)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn costs(wgsl: &str) -> Vec<EntryCost> {
        let module = naga::front::wgsl::parse_str(wgsl).unwrap_or_else(|e| panic!("{}", e.emit_to_string(wgsl)));
        let info = crate::compose::validator(crate::variant::Precision::F32)
            .validate(&module)
            .unwrap_or_else(|e| panic!("{e:?}"));
        module_entry_costs(&module, &info, "test").unwrap()
    }

    const HEADER: &str = "@group(0) @binding(0) var t: texture_2d<f32>;
        const N: u32 = 6u;
        fn one(p: vec2<i32>) -> f32 { return textureLoad(t, p, 0).r; }
    ";

    #[test]
    fn counts_loads_times_static_trip_counts() {
        let src = format!(
            "{HEADER}
            @fragment fn main(@builtin(position) c: vec4<f32>) -> @location(0) vec4<f32> {{
                let p = vec2<i32>(c.xy);
                var sum = one(p);                                  // 1
                for (var i = 0u; i < N; i++) {{                     // 6 trips
                    sum += one(p + vec2<i32>(i32(i), 0));
                    for (var j = -2; j <= 2; j++) {{                // 5 trips, nested: 30
                        sum += textureLoad(t, p + vec2<i32>(j, 1), 0).r;
                    }}
                }}
                for (var k = 10; k > 0; k -= 3) {{                  // 10, 7, 4, 1: 4 trips
                    if sum > 0.5 {{ sum += one(p); }}              // a branch counts as taken
                }}
                var m = 3;
                for (var q = 0; q < 8; q++) {{ m = m + 1; }}       // 8 trips, no loads
                return vec4<f32>(sum);
            }}"
        );
        let c = &costs(&src)[0];
        assert_eq!((c.entry_point.as_str(), c.stage.as_str()), ("main", "fragment"));
        assert_eq!(c.image_loads, 1 + 6 + 30 + 4, "{c:?}");
        assert_eq!(c.unknown_loops, 0, "{c:?}");
        // `one` is counted once statically however often it is called; plus the inner load.
        assert_eq!(c.image_loads_static, 2, "{c:?}");
        assert!(c.expressions > c.expressions_static && c.spirv_words > 0, "{c:?}");
    }

    #[test]
    fn loops_of_unknown_shape_count_once() {
        let src = format!(
            "{HEADER}
            @fragment fn main(@builtin(position) c: vec4<f32>) -> @location(0) vec4<f32> {{
                let p = vec2<i32>(c.xy);
                var sum = 0.0;
                let n = i32(c.x);
                for (var i = 0; i < n; i++) {{ sum += one(p); }}    // run-time bound
                for (var i = 0; i < 4; i++) {{ i += 1; sum += one(p); }} // counter written in the body
                var w = 0;
                loop {{ sum += one(p); w++; if w >= 3 {{ break; }} }}   // not for-shaped
                return vec4<f32>(sum);
            }}"
        );
        let c = &costs(&src)[0];
        assert_eq!((c.image_loads, c.unknown_loops), (3, 3), "{c:?}");
    }
}
