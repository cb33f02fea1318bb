// Instanced meshes (unit sphere, unit cylinder) with simple two-light shading that reads well
// on white paper. World space: ISO 8855 vehicle frame, metres. Colours are linear RGB; the
// render target is sRGB, so the hardware encodes them.

struct Globals {
    clip_from_world: mat4x4<f32>,
    // xyz: eye position (world).
    eye: vec4<f32>,
    // xyz: unit direction toward the key light (world); w = 1 when the target is not sRGB and
    // the shader must encode its linear colour itself (egui's swapchain), 0 otherwise.
    light: vec4<f32>,
};

@group(0) @binding(0) var<uniform> globals: Globals;

// The sRGB transfer function (IEC 61966-2-1), for targets that do not apply it themselves.
fn encode_srgb(linear: vec3<f32>) -> vec3<f32> {
    let low = linear * 12.92;
    let high = 1.055 * pow(linear, vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(high, low, linear <= vec3<f32>(0.0031308));
}

fn output(linear: vec3<f32>) -> vec4<f32> {
    if globals.light.w > 0.5 {
        return vec4<f32>(encode_srgb(linear), 1.0);
    }
    return vec4<f32>(linear, 1.0);
}

struct VertexIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    // world_from_unit, by columns.
    @location(2) m0: vec4<f32>,
    @location(3) m1: vec4<f32>,
    @location(4) m2: vec4<f32>,
    @location(5) m3: vec4<f32>,
    @location(6) color: vec4<f32>,
};

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) normal: vec3<f32>,
    @location(1) world: vec3<f32>,
    @location(2) color: vec4<f32>,
};

@vertex
fn vs_main(v: VertexIn) -> VertexOut {
    let world_from_unit = mat4x4<f32>(v.m0, v.m1, v.m2, v.m3);
    let world = world_from_unit * vec4<f32>(v.position, 1.0);
    // The transforms are rotation × axis scale, so the normal matrix R S⁻¹ is M S⁻².
    let scale_sq = vec3<f32>(dot(v.m0.xyz, v.m0.xyz), dot(v.m1.xyz, v.m1.xyz), dot(v.m2.xyz, v.m2.xyz));
    let normal = mat3x3<f32>(v.m0.xyz, v.m1.xyz, v.m2.xyz) * (v.normal / scale_sq);
    var out: VertexOut;
    out.clip = globals.clip_from_world * world;
    out.normal = normal;
    out.world = world.xyz;
    out.color = v.color;
    return out;
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    let n = normalize(in.normal);
    let to_eye = normalize(globals.eye.xyz - in.world);
    let key = max(dot(n, globals.light.xyz), 0.0);
    let head = abs(dot(n, to_eye));
    let half_vector = normalize(globals.light.xyz + to_eye);
    let specular = pow(max(dot(n, half_vector), 0.0), 48.0) * 0.25;
    let shade = 0.28 + 0.42 * key + 0.38 * head;
    return output(in.color.rgb * shade + vec3<f32>(specular));
}
