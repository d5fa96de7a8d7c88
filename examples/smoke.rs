use std::collections::BTreeMap;
use glam::{Mat4, Vec4};
use ssaogen::gpu::{self, Api, Gpu, Inputs, Language};

fn main() {
    let (w, h) = (64u32, 64u32);
    let proj = Mat4::perspective_rh(60f32.to_radians(), 1.0, 100.0, 0.1);
    let inv = proj.inverse();
    let mut depth = vec![0f32; (w * h) as usize];
    let mut normal = vec![[0f32; 4]; (w * h) as usize];
    let mut color = vec![[0.5f32, 0.5, 0.5, 1.0]; (w * h) as usize];
    for y in 0..h { for x in 0..w {
        let i = (y * w + x) as usize;
        if y < 8 { color[i] = [0.5,0.7,1.0,1.0]; continue; } // sky
        let ndc = Vec4::new((x as f32 + 0.5) / w as f32 * 2.0 - 1.0, 1.0 - (y as f32 + 0.5) / h as f32 * 2.0, 0.5, 1.0);
        let p = inv * ndc; let dir = (p.truncate() / p.w).normalize();
        let z = if (20..44).contains(&x) && (20..44).contains(&y) { -4.5 } else { -5.0 };
        let t = z / dir.z; let pos = dir * t;
        let c = proj * pos.extend(1.0);
        depth[i] = c.z / c.w;
        normal[i] = [0.0, 0.0, 1.0, 1.0];
        if x < 10 { color[i] = [0.9, 0.1, 0.1, 1.0]; }
    }}
    let inputs = Inputs { width: w, height: h, depth: &depth, normal: &normal, color: &color, projection: proj, knobs: BTreeMap::new() };
    let variant = std::env::args().nth(1).unwrap_or("seed-simple".into());
    let dir = std::path::Path::new("/tmp/gen1").join(&variant);
    let vk = Gpu::new(Api::Vulkan).unwrap();
    println!("vulkan: {}", vk.adapter_name);
    let gl = Gpu::new(Api::Gl);
    match &gl { Ok(g) => println!("gl: {}", g.adapter_name), Err(e) => println!("gl error: {e}") }
    let mut results = vec![];
    for lang in Language::ALL {
        let g = if lang.api() == Api::Gl { match &gl { Ok(g) => g, Err(_) => continue } } else { &vk };
        match gpu::run_dir(g, lang, &dir, &inputs) {
            Ok(r) => {
                let mean: f32 = r.ao.iter().sum::<f32>() / r.ao.len() as f32;
                let nan = r.ao.iter().chain(r.final_color.iter().flatten()).filter(|v| !v.is_finite()).count();
                println!("{}: mean ao {mean:.5} raw[32*64+32]={:.4} nonfinite={nan} times={:?}", lang.name(), r.ao_raw[(40*64+12) as usize], r.pass_ns);
                results.push((lang, r));
            }
            Err(e) => println!("{}: ERROR {e}", lang.name()),
        }
    }
    for (l, r) in &results[1..] {
        let d = r.ao.iter().zip(&results[0].1.ao).map(|(a, b)| (a - b).abs()).fold(0f32, f32::max);
        let dc = r.final_color.iter().flatten().zip(results[0].1.final_color.iter().flatten()).map(|(a, b)| (a - b).abs()).fold(0f32, f32::max);
        println!("{} vs wgsl: max ao diff {d:e}, max color diff {dc:e}", l.name());
        let diffs: Vec<usize> = (0..r.ao_raw.len()).filter(|&i| (r.ao_raw[i] - results[0].1.ao_raw[i]).abs() > 1e-6).collect();
        let bd: Vec<usize> = (0..r.ao.len()).filter(|&i| (r.ao[i] - results[0].1.ao[i]).abs() > 1e-6).collect();
        println!("  {} blurred differ; first: {:?}", bd.len(), bd.iter().take(6).map(|&i| (i % 64, i / 64, r.ao[i], results[0].1.ao[i], r.ao_raw[i])).collect::<Vec<_>>());
        let cd: Vec<usize> = (0..r.ao.len()).filter(|&i| (r.final_color[i][0] - results[0].1.final_color[i][0]).abs() > 1e-6).collect();
        println!("  {} final differ; first: {:?}", cd.len(), cd.iter().take(4).map(|&i| (i % 64, i / 64, r.final_color[i], results[0].1.final_color[i])).collect::<Vec<_>>());
        println!("  {} raw pixels differ; first: {:?}", diffs.len(), diffs.iter().take(8).map(|&i| (i % 64, i / 64, r.ao_raw[i], results[0].1.ao_raw[i])).collect::<Vec<_>>());
    }
}
