// The output's encoding (lighting/gamma.h): with ENCODE_SRGB, the exact sRGB curve on each
// channel of the final colour, clamped first as the framebuffer would; else the colour as it is.
vec3 encodeOutput(vec3 c) {
#ifdef ENCODE_SRGB
    vec3 x = clamp(c, 0.0, 1.0);
    vec3 curve = 1.055 * pow(x, vec3(1.0 / 2.4)) - 0.055;
    return mix(curve, 12.92 * x, lessThanEqual(x, vec3(0.0031308)));
#else
    return c;
#endif
}
