//! Engine profiles: the input conventions an engine really hands an AO pass, so that
//! `profile: UnityUrp` is all a variant file needs to say about its inputs. Each fact carries its
//! source; the README's profile table is checked against this one.

use serde::{Deserialize, Serialize};

use super::inputs::{Depth, Encoding, Inputs, NdcY, Normals, Origin};
use super::Output;
use crate::format::Format;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Profile {
    /// Unity 6 URP on D3D11/12, Vulkan and Metal (UNITY_REVERSED_Z).
    UnityUrp,
    /// Unity 6 URP on OpenGL Core and OpenGL ES.
    UnityUrpOpenGl,
    /// Unreal Engine 5, legacy G-buffer (not Substrate).
    Unreal5,
    /// Bevy 0.15 and later (depth and normal prepasses).
    Bevy,
    /// Godot 4.3 and later, Forward+.
    Godot4,
    /// A plain WebGPU or Vulkan application: standard depth, view-space float normals.
    WebGpu,
}

/// What a profile sets, and where each fact comes from.
#[derive(Debug, Clone, Copy)]
pub struct ProfileInfo {
    pub profile: Profile,
    pub engine: &'static str,
    pub inputs: Inputs,
    /// The format the engine's normal texture has, one of the normal input's accepted formats.
    pub normal_format: Option<Format>,
    /// Whether the engine's perspective projection has no far plane (reversed-Z depth reaching
    /// 0 at infinity). The shaders do not care; a G-buffer made for the profile does.
    pub infinite_far: bool,
    pub depth_texture: &'static str,
    pub normal_texture: &'static str,
    /// How the engine consumes AO (what an integration hands it).
    pub ao_consumed: &'static str,
    /// The output a variant of this profile gets unless its file says otherwise: the AO alone
    /// where the engine consumes a visibility texture.
    pub output: Output,
    pub sources: &'static [&'static str],
}

pub const PROFILES: &[ProfileInfo] = &[
    ProfileInfo {
        profile: Profile::UnityUrp,
        engine: "Unity 6 URP, D3D11/12, Vulkan, Metal",
        inputs: Inputs {
            depth: Depth::ReversedZ,
            normals: Normals::World(Encoding::Float),
            origin: Origin::TopLeft,
            ndc_y: NdcY::Up,
        },
        normal_format: Some(Format::Rgba8snorm),
        infinite_far: false,
        depth_texture: "_CameraDepthTexture (raw device depth, reversed, finite far; sky 0)",
        normal_texture: "_CameraNormalsTexture (world-space xyz, R8G8B8A8_SNorm)",
        ao_consumed: "_ScreenSpaceOcclusionTexture, visibility in r, on indirect light (direct by _AmbientOcclusionParam.w)",
        output: Output::Visibility,
        sources: &[
            "https://github.com/Unity-Technologies/Graphics/blob/0e4ca4d7/Packages/com.unity.render-pipelines.core/ShaderLibrary/API/Vulkan.hlsl",
            "https://github.com/Unity-Technologies/Graphics/blob/09405926/Packages/com.unity.render-pipelines.universal/ShaderLibrary/DeclareDepthTexture.hlsl",
            "https://github.com/Unity-Technologies/Graphics/blob/09e812d2/Packages/com.unity.render-pipelines.universal/Runtime/Passes/DepthNormalOnlyPass.cs",
            "https://github.com/Unity-Technologies/Graphics/blob/1097f60e/Packages/com.unity.render-pipelines.universal/Shaders/LitDepthNormalsPass.hlsl",
            "https://github.com/Unity-Technologies/Graphics/blob/6a723fff/Packages/com.unity.render-pipelines.universal/Runtime/Passes/ScreenSpaceAmbientOcclusionPass.cs",
        ],
    },
    ProfileInfo {
        profile: Profile::UnityUrpOpenGl,
        engine: "Unity 6 URP, OpenGL Core / OpenGL ES",
        inputs: Inputs {
            depth: Depth::OpenGl,
            normals: Normals::World(Encoding::Float),
            origin: Origin::BottomLeft,
            ndc_y: NdcY::Up,
        },
        normal_format: Some(Format::Rgba8snorm),
        infinite_far: false,
        depth_texture: "_CameraDepthTexture (window depth of a [-1, 1] projection, 0 = near; sky 1)",
        normal_texture: "_CameraNormalsTexture (world-space xyz, R8G8B8A8_SNorm)",
        ao_consumed: "_ScreenSpaceOcclusionTexture, visibility in r, on indirect light",
        output: Output::Visibility,
        sources: &[
            "https://github.com/Unity-Technologies/Graphics/blob/0b8dbedb/Packages/com.unity.render-pipelines.core/ShaderLibrary/API/GLCore.hlsl",
            "https://github.com/Unity-Technologies/Graphics/blob/09e812d2/Packages/com.unity.render-pipelines.universal/Runtime/Passes/DepthNormalOnlyPass.cs",
        ],
    },
    ProfileInfo {
        profile: Profile::Unreal5,
        engine: "Unreal Engine 5 (legacy G-buffer)",
        inputs: Inputs {
            depth: Depth::ReversedZ,
            normals: Normals::World(Encoding::Unorm),
            origin: Origin::TopLeft,
            ndc_y: NdcY::Up,
        },
        normal_format: Some(Format::Rgb10a2unorm),
        infinite_far: true,
        depth_texture: "SceneTextures.SceneDepthTexture (device Z, reversed, infinite far; sky 0)",
        normal_texture: "GBufferA (world-space n * 0.5 + 0.5, 10:10:10:2 unorm)",
        ao_consumed: "ScreenSpaceAO (PF_G8), visibility in r, on ambient / indirect light only",
        output: Output::Visibility,
        sources: &[
            "Engine/Shaders/Private/DeferredShadingCommon.ush (EncodeNormal), UE5 source (access-restricted: https://github.com/EpicGames/UnrealEngine)",
            "Engine/Source/Runtime/RenderCore/Private/GBufferInfo.cpp (GBT_Unorm_10_10_10_2), UE5 source",
            "Engine/Source/Runtime/Renderer/Private/PostProcess/PostProcessAmbientOcclusion.cpp (PF_G8, cleared white), UE5 source",
            "https://dev.epicgames.com/documentation/en-us/unreal-engine/ambient-occlusion?application_version=4.27",
        ],
    },
    ProfileInfo {
        profile: Profile::Bevy,
        engine: "Bevy 0.15+",
        inputs: Inputs {
            depth: Depth::ReversedZ,
            normals: Normals::World(Encoding::Unorm),
            origin: Origin::TopLeft,
            ndc_y: NdcY::Up,
        },
        normal_format: Some(Format::Rgb10a2unorm),
        infinite_far: true,
        depth_texture: "prepass depth (Depth32Float, reversed, infinite far for perspective; sky 0)",
        normal_texture: "normal prepass (world-space n * 0.5 + 0.5, Rgb10a2Unorm)",
        ao_consumed: "ScreenSpaceAmbientOcclusionResources texture (R16Float), visibility in r, on indirect diffuse and specular",
        output: Output::Visibility,
        sources: &[
            "https://github.com/bevyengine/bevy/blob/4805ca792c3e94eef07afd6fa9a2712f388c9a67/crates/bevy_camera/src/projection.rs#L339-L340",
            "https://github.com/bevyengine/bevy/blob/4805ca792c3e94eef07afd6fa9a2712f388c9a67/crates/bevy_core_pipeline/src/prepass/mod.rs#L59",
            "https://github.com/bevyengine/bevy/blob/4805ca792c3e94eef07afd6fa9a2712f388c9a67/crates/bevy_pbr/src/render/pbr_prepass.wesl#L138-L140",
            "https://github.com/bevyengine/bevy/blob/4805ca792c3e94eef07afd6fa9a2712f388c9a67/crates/bevy_pbr/src/ssao/ssao.wesl#L78-L93",
        ],
    },
    ProfileInfo {
        profile: Profile::Godot4,
        engine: "Godot 4.3+ Forward+",
        inputs: Inputs {
            depth: Depth::ReversedZ,
            normals: Normals::View(Encoding::Unorm),
            origin: Origin::TopLeft,
            ndc_y: NdcY::Up,
        },
        normal_format: Some(Format::Rgba8unorm),
        infinite_far: false,
        depth_texture: "depth buffer (device depth, reversed since 4.3, finite far; sky 0)",
        normal_texture: "normal_roughness (view-space best-fit normal * 0.5 + 0.5 in rgb, roughness in a; R8G8B8A8_UNORM)",
        ao_consumed: "RB_SCOPE_SSAO/RB_FINAL (R8_UNORM), visibility in r, on ambient light",
        output: Output::Visibility,
        sources: &[
            "https://godotengine.org/article/introducing-reverse-z/",
            "https://github.com/godotengine/godot/blob/0001ea78/servers/rendering/renderer_rd/forward_clustered/render_forward_clustered.cpp",
            "https://github.com/godotengine/godot/blob/01100b24/servers/rendering/renderer_rd/shaders/effects/ssao.glsl",
            "https://github.com/godotengine/godot/pull/86316",
        ],
    },
    ProfileInfo {
        profile: Profile::WebGpu,
        engine: "plain WebGPU / Vulkan",
        inputs: Inputs {
            depth: Depth::Standard,
            normals: Normals::View(Encoding::Float),
            origin: Origin::TopLeft,
            ndc_y: NdcY::Up,
        },
        normal_format: None,
        infinite_far: false,
        depth_texture: "the application's depth (NDC z in [0, 1], 0 = near; sky 1, the usual clear)",
        normal_texture: "the application's view-space normals as floats",
        ao_consumed: "the application's choice",
        output: Output::Composite,
        sources: &["https://www.w3.org/TR/webgpu/#coordinate-systems"],
    },
];

impl Profile {
    pub fn info(self) -> &'static ProfileInfo {
        PROFILES.iter().find(|p| p.profile == self).expect("every profile is in the table")
    }
}
