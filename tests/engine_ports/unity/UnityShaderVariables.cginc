// Test stand-in for Unity's UnityShaderVariables.cginc. unity_WorldToCamera is a uniform that
// Unity sets per camera; here it is a fixed rotation of 0s and 1s (exact in float, and not
// its own transpose): camera = (world.z, world.x, world.y). The test encodes its normals with
// the same rotation.
static const float4x4 unity_WorldToCamera = float4x4(
    0.0, 0.0, 1.0, 0.0,
    1.0, 0.0, 0.0, 0.0,
    0.0, 1.0, 0.0, 0.0,
    0.0, 0.0, 0.0, 1.0);
