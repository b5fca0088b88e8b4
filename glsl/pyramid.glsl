// The neural texture pyramid P (NEUMIP.md §3): a GL mip chain read with hardware trilinear
// filtering, one textureLod per RGBA texture: samplePyramid(uv, level, out vec4[LATENT_TEXTURES])
// and its samplers uPyramid0.. are generated before this file (render/shader_source.cpp,
// textureSetGlsl), one fetch per ceil(channels / 4) texture.

// Level of the footprint of this pixel: ρ = the longer screen-space derivative of the un-offset
// uv, in level-0 texels; σ = kPixelFilterSigma ρ; l = clamp(log2(σ / σ0), 0, L - 1).
float footprintLevel(vec2 uv) {
    vec2 dx = dFdx(uv) * float(PYRAMID_RESOLUTION), dy = dFdy(uv) * float(PYRAMID_RESOLUTION);
    float rho = max(length(dx), length(dy));
    float sigma = PIXEL_FILTER_SIGMA * rho;
    return clamp(log2(max(sigma, 1e-30) / BASE_RADIUS), 0.0, float(PYRAMID_LEVELS - 1));
}
