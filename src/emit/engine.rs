//! What the engine integration files (Unity's renderer feature, Unreal's view extension) do, in
//! one place: the passes in order with the texture behind each binding they read, every target
//! with its format and size class, the uniform block, and how the result reaches the engine.
//! Built from the pass graph and reflection.json's passes only; unity.rs and unreal.rs write
//! their engine's code by looping over it, so neither decides a pass, a size or a binding.

use super::layout::Layout;
use super::reflection;
use crate::compose::Composed;
use crate::graph::{Format, PassGraph, SizeClass};
use crate::variant::{Bleed, Luminance};

#[derive(Debug, Clone)]
pub struct Target {
    pub name: String,
    pub format: Format,
    pub size: SizeClass,
}

#[derive(Debug, Clone)]
pub struct Read {
    pub binding: String,
    pub texture: String,
    /// Whether the texture is a G-buffer input (the engine's) rather than an earlier target.
    pub input: bool,
}

#[derive(Debug, Clone)]
pub struct Pass {
    pub index: usize,
    pub name: String,
    pub vertex: String,
    pub fragment: String,
    pub reads: Vec<Read>,
    pub writes: String,
}

pub use crate::reflection::UniformField as Field;

/// What the engine gets from the last pass.
#[derive(Debug, Clone, PartialEq)]
pub enum Handoff {
    /// `output: Visibility`: the AO alone (r = visibility), for the engine's indirect light.
    Visibility(String),
    /// `output: Composite`: the final color, color * visibility (+ bleed), over the whole
    /// image, direct light included.
    Composite(String),
}

#[derive(Debug, Clone)]
pub struct Plan {
    pub passes: Vec<Pass>,
    /// Every pass's target, in pass order.
    pub targets: Vec<Target>,
    /// The G-buffer inputs some pass reads, in the graph's order.
    pub inputs: Vec<String>,
    pub fields: Vec<Field>,
    pub handoff: Handoff,
    /// Whether a pass's result depends on the lit color (luminance modulation, bleed, the
    /// composite): an engine then has to run the passes after its opaque lighting.
    pub needs_lit_color: bool,
}

impl Plan {
    pub fn of(c: &Composed, layout: &Layout) -> Plan {
        let graph = PassGraph::of(&c.variant);
        let passes: Vec<Pass> = reflection::passes(&graph, layout)
            .into_iter()
            .enumerate()
            .map(|(index, p)| Pass {
                index,
                reads: p
                    .reads
                    .iter()
                    .map(|r| Read {
                        binding: r.binding.clone(),
                        texture: r.texture.clone(),
                        input: !graph.is_target(&r.texture),
                    })
                    .collect(),
                name: p.name,
                vertex: p.vertex,
                fragment: p.fragment,
                writes: p.writes,
            })
            .collect();
        let targets = passes
            .iter()
            .map(|p| {
                let t = graph.texture(&p.writes).expect("every pass writes a texture of the graph");
                Target { name: t.name.to_owned(), format: t.format, size: t.resolution }
            })
            .collect();
        let inputs = graph
            .textures
            .iter()
            .filter(|t| !graph.is_target(t.name))
            .filter(|t| passes.iter().any(|p| p.reads.iter().any(|r| r.texture == t.name)))
            .map(|t| t.name.to_owned())
            .collect();
        let fields = layout.uniform_block.iter().flat_map(|b| b.fields.clone()).collect();
        let handoff = match (graph.visibility, graph.final_color) {
            (Some(v), _) => Handoff::Visibility(v.to_owned()),
            (None, Some(f)) => Handoff::Composite(f.to_owned()),
            (None, None) => unreachable!("every graph writes the visibility or the final color"),
        };
        let needs_lit_color = match &c.variant.ao {
            None => true,
            Some(ao) => {
                matches!(handoff, Handoff::Composite(_)) || ao.luminance != Luminance::Off || ao.bleed != Bleed::Off
            }
        };
        Plan { passes, targets, inputs, fields, handoff, needs_lit_color }
    }

    pub fn target(&self, name: &str) -> Option<&Target> {
        self.targets.iter().find(|t| t.name == name)
    }

    /// The knobs: the fields with a default.
    pub fn knobs(&self) -> impl Iterator<Item = &Field> {
        self.fields.iter().filter(|f| f.default.is_some())
    }
}
