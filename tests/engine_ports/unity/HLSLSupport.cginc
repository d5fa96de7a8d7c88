// Test stand-in for Unity's HLSLSupport.cginc, with only what the generated shaders use.
// Unity sets UNITY_REVERSED_Z on D3D-like platforms, not on OpenGL; the test defines one
// SHADER_API_* macro before the shader, as Unity's compiler does.
#if defined(SHADER_API_D3D11) || defined(SHADER_API_VULKAN) || defined(SHADER_API_METAL)
#define UNITY_REVERSED_Z 1
#endif
