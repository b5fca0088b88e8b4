// The neural texture pyramid P (NEUMIP.md §3): a GL mip chain read with hardware trilinear
// filtering, one textureLod per RGBA texture (LATENT_TEXTURES = ceil(channels / 4), at most 4).
uniform sampler2D uPyramid0;
#if LATENT_TEXTURES > 1
uniform sampler2D uPyramid1;
#endif
#if LATENT_TEXTURES > 2
uniform sampler2D uPyramid2;
#endif
#if LATENT_TEXTURES > 3
uniform sampler2D uPyramid3;
#endif

// Level of the footprint of this pixel: ρ = the longer screen-space derivative of the un-offset
// uv, in level-0 texels; σ = kPixelFilterSigma ρ; l = clamp(log2(σ / σ0), 0, L - 1).
float footprintLevel(vec2 uv) {
    vec2 dx = dFdx(uv) * float(PYRAMID_RESOLUTION), dy = dFdy(uv) * float(PYRAMID_RESOLUTION);
    float rho = max(length(dx), length(dy));
    float sigma = PIXEL_FILTER_SIGMA * rho;
    return clamp(log2(max(sigma, 1e-30) / BASE_RADIUS), 0.0, float(PYRAMID_LEVELS - 1));
}

void samplePyramid(vec2 uv, float level, out vec4 latent[LATENT_TEXTURES]) {
    latent[0] = textureLod(uPyramid0, uv, level);
#if LATENT_TEXTURES > 1
    latent[1] = textureLod(uPyramid1, uv, level);
#endif
#if LATENT_TEXTURES > 2
    latent[2] = textureLod(uPyramid2, uv, level);
#endif
#if LATENT_TEXTURES > 3
    latent[3] = textureLod(uPyramid3, uv, level);
#endif
}
