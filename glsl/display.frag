// Display transform for the window: exposure in stops, then sRGB. PNG files get the same
// transform on the CPU (imaging/tonemap.cpp).
in vec2 vScreen;
uniform sampler2D uImage;
uniform float uExposureScale;
out vec4 fragColor;

float linearToSrgb(float x) {
    x = clamp(x, 0.0, 1.0);
    return x <= 0.0031308 ? 12.92 * x : 1.055 * pow(x, 1.0 / 2.4) - 0.055;
}

void main() {
    vec3 c = texture(uImage, vScreen).rgb * uExposureScale;
    fragColor = vec4(linearToSrgb(c.r), linearToSrgb(c.g), linearToSrgb(c.b), 1.0);
}
