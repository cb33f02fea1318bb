// Instanced meshes (unit sphere, unit cylinder) with simple two-light shading that reads well
// on white paper. Needs common.wgsl (Globals, output) before it.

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
    return output_alpha(in.color.rgb * shade + vec3<f32>(specular), in.color.a);
}
