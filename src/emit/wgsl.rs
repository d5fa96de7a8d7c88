//! WGSL back end: naga's WGSL writer over the compacted module.

use super::{backend_error, Layout, OutputFile};
use crate::compose::Composed;
use crate::error::Result;

#[derive(Debug, Clone)]
pub struct Options {
    pub flags: naga::back::wgsl::WriterFlags,
}

impl Default for Options {
    fn default() -> Self {
        Options { flags: naga::back::wgsl::WriterFlags::empty() }
    }
}

pub fn write(c: &Composed, _layout: &Layout, options: &Options) -> Result<Vec<OutputFile>> {
    let text =
        naga::back::wgsl::write_string(&c.module, &c.info, options.flags).map_err(|e| backend_error(c, "wgsl", e))?;
    Ok(vec![OutputFile::new(format!("{}.wgsl", c.name), text.into_bytes())])
}
