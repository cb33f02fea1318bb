//! The design file's tables as serde reads them: every key a file may hold, each value with
//! its span (for the line an error names). Strict: unknown keys are errors.

use std::collections::BTreeMap;

use serde::Deserialize;
use toml::Spanned;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct DesignFile {
    pub(super) format_version: Spanned<i64>,
    pub(super) name: String,
    pub(super) vehicle: VehicleFile,
    pub(super) handling: Option<HandlingFile>,
    pub(super) front: Option<AxleFile>,
    pub(super) rear: Option<AxleFile>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct VehicleFile {
    pub(super) wheelbase_mm: Spanned<f64>,
    pub(super) cg_height_mm: Spanned<f64>,
    pub(super) front_brake_fraction: Spanned<f64>,
    pub(super) front_drive_fraction: Spanned<f64>,
    pub(super) mass_kg: Option<Spanned<f64>>,
    pub(super) cg_x_mm: Option<Spanned<f64>>,
    pub(super) pitch_gyradius_mm: Option<Spanned<f64>>,
    pub(super) pitch_inertia_kg_m2: Option<Spanned<f64>>,
    pub(super) roll_inertia_kg_m2: Option<Spanned<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct HandlingFile {
    pub(super) speed_kph: Spanned<f64>,
    pub(super) steering_ratio: Spanned<f64>,
    pub(super) yaw_inertia_kg_m2: Spanned<f64>,
    pub(super) roll_yaw_product_kg_m2: Option<Spanned<f64>>,
    pub(super) front_cornering_stiffness_n_per_deg: Spanned<f64>,
    pub(super) rear_cornering_stiffness_n_per_deg: Spanned<f64>,
    pub(super) camber_stiffness_n_per_deg: Option<Spanned<f64>>,
    pub(super) load_sensitivity: Option<Spanned<f64>>,
    pub(super) front_steer_compliance_deg_per_kn: Option<Spanned<f64>>,
    pub(super) rear_steer_compliance_deg_per_kn: Option<Spanned<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct SpringFile {
    pub(super) rate_n_per_mm: Option<Spanned<f64>>,
    pub(super) wheel_rate_n_per_mm: Option<Spanned<f64>>,
    pub(super) torsion_bar_nm_per_deg: Option<Spanned<f64>>,
    pub(super) free_length_mm: Option<Spanned<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct ArbFile {
    pub(super) torsional_rate_nm_per_deg: Option<Spanned<f64>>,
    pub(super) diameter_mm: Option<Spanned<f64>>,
    pub(super) inner_diameter_mm: Option<Spanned<f64>>,
    pub(super) active_length_mm: Option<Spanned<f64>>,
    pub(super) shear_modulus_gpa: Option<Spanned<f64>>,
    pub(super) lever_arm_mm: Option<Spanned<f64>>,
    pub(super) motion_ratio: Option<Spanned<f64>>,
}

/// `[axle.heave]`: the heave (third) spring between the rockers.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct HeaveFile {
    pub(super) rate_n_per_mm: Spanned<f64>,
}

/// `[axle.setup]`: the set-up adjustments.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct SetupFile {
    pub(super) tie_rod_change_mm: Option<Spanned<f64>>,
    pub(super) camber_shim_mm: Option<Spanned<f64>>,
    pub(super) shim_normal: Option<VectorValue>,
    pub(super) pushrod_change_mm: Option<Spanned<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct DamperFile {
    pub(super) rate_n_s_per_m: Spanned<f64>,
    pub(super) bump_n_s_per_m: Option<Spanned<f64>>,
    pub(super) rebound_n_s_per_m: Option<Spanned<f64>>,
}

#[derive(Deserialize, Clone, Copy)]
#[serde(rename_all = "snake_case")]
pub(super) enum TopologyName {
    DoubleWishbone,
    Macpherson,
    FiveLink,
}

#[derive(Deserialize, Clone, Copy, Default)]
#[serde(rename_all = "snake_case")]
pub(super) enum BrakesName {
    #[default]
    Outboard,
    Inboard,
}

#[derive(Deserialize, Clone, Copy, Default)]
#[serde(rename_all = "snake_case")]
pub(super) enum DriveName {
    #[default]
    None,
    HalfShaft,
    SolidAxle,
}

pub(super) type PointTable = Spanned<BTreeMap<String, Spanned<Vec<f64>>>>;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct AxleFile {
    pub(super) topology: TopologyName,
    #[serde(default)]
    pub(super) brakes: BrakesName,
    #[serde(default)]
    pub(super) drive: DriveName,
    pub(super) steer_link: Option<Spanned<String>>,
    pub(super) spring_lower_on: Option<Spanned<String>>,
    pub(super) damper_lower_on: Option<Spanned<String>>,
    pub(super) pushrod_on: Option<Spanned<String>>,
    pub(super) arb_link_on: Option<Spanned<String>>,
    pub(super) arb_type: Option<Spanned<String>>,
    pub(super) hardpoints: PointTable,
    pub(super) right_hardpoints: Option<PointTable>,
    pub(super) wheel: Spanned<WheelFile>,
    pub(super) unsprung_mass_kg: Option<Spanned<f64>>,
    pub(super) tyre_rate_n_per_mm: Option<Spanned<f64>>,
    pub(super) spring: Option<Spanned<SpringFile>>,
    pub(super) arb: Option<Spanned<ArbFile>>,
    pub(super) heave: Option<Spanned<HeaveFile>>,
    pub(super) setup: Option<Spanned<SetupFile>>,
    pub(super) damper: Option<Spanned<DamperFile>>,
    pub(super) kc: Option<Spanned<KcFile>>,
    pub(super) bushings: Option<Spanned<BTreeMap<String, Spanned<BushingFile>>>>,
    pub(super) subframe: Option<Spanned<SubframeFile>>,
    pub(super) chrono: Option<Spanned<ChronoFile>>,
}

/// `[axle.chrono]`: what an import from Chrono remembers for the export.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct ChronoFile {
    pub(super) origin_mm: VectorValue,
}

/// `[axle.kc]`: the K&C rig's reference.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct KcFile {
    pub(super) static_load_n: Option<Spanned<f64>>,
    pub(super) rack_on: Option<Spanned<RackName>>,
}

#[derive(Deserialize, Clone, Copy, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub(super) enum RackName {
    Body,
    Subframe,
}

/// A vector `[x, y, z]` with its span.
pub(super) type VectorValue = Spanned<Vec<f64>>;

/// A force–deflection curve `[[deflection, force], ...]` with its span.
pub(super) type CurveValue = Spanned<Vec<Vec<f64>>>;

/// `[axle.bushings.POINT]`: axisymmetric or orthotropic rates, optional curves.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct BushingFile {
    pub(super) radial_n_per_mm: Option<Spanned<f64>>,
    pub(super) axial_n_per_mm: Option<Spanned<f64>>,
    pub(super) conical_nm_per_deg: Option<Spanned<f64>>,
    pub(super) torsional_nm_per_deg: Option<Spanned<f64>>,
    pub(super) axis: Option<VectorValue>,
    pub(super) frame_x: Option<VectorValue>,
    pub(super) frame_y: Option<VectorValue>,
    pub(super) translational_n_per_mm: Option<VectorValue>,
    pub(super) rotational_nm_per_deg: Option<VectorValue>,
    pub(super) curve_x_mm_n: Option<CurveValue>,
    pub(super) curve_y_mm_n: Option<CurveValue>,
    pub(super) curve_z_mm_n: Option<CurveValue>,
    pub(super) curve_rx_deg_nm: Option<CurveValue>,
    pub(super) curve_ry_deg_nm: Option<CurveValue>,
    pub(super) curve_rz_deg_nm: Option<CurveValue>,
}

/// `[axle.subframe]`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct SubframeFile {
    pub(super) carries: Spanned<Vec<Spanned<String>>>,
    pub(super) mounts: Spanned<Vec<Spanned<String>>>,
    /// A tube frame: its own nodes (left side, mm) and its members.
    pub(super) nodes: Option<PointTable>,
    pub(super) members: Option<Spanned<Vec<Spanned<MemberFile>>>>,
    /// Or a condensed matrix from an FE tool (DMIG punch or CSV), relative to the design file.
    pub(super) stiffness_file: Option<Spanned<String>>,
    pub(super) matrix: Option<Spanned<String>>,
    pub(super) grids: Option<Spanned<BTreeMap<String, Spanned<String>>>>,
    pub(super) length_unit: Option<Spanned<String>>,
    pub(super) force_unit: Option<Spanned<String>>,
}

/// `[[axle.subframe.members]]`: ends, a tube or a general section, orientation, material.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct MemberFile {
    pub(super) from: Spanned<String>,
    pub(super) to: Spanned<String>,
    pub(super) tube: Option<VectorValue>,
    pub(super) area_mm2: Option<Spanned<f64>>,
    pub(super) iy_mm4: Option<Spanned<f64>>,
    pub(super) iz_mm4: Option<Spanned<f64>>,
    pub(super) j_mm4: Option<Spanned<f64>>,
    pub(super) orientation: Option<VectorValue>,
    pub(super) e_gpa: Option<Spanned<f64>>,
    pub(super) g_gpa: Option<Spanned<f64>>,
    pub(super) density_kg_m3: Option<Spanned<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct WheelFile {
    pub(super) static_camber_deg: Spanned<f64>,
    pub(super) static_toe_deg: Spanned<f64>,
    pub(super) tyre_loaded_radius_mm: Option<Spanned<f64>>,
    pub(super) tyre: Option<Spanned<String>>,
    pub(super) tyre_section_width_mm: Option<Spanned<f64>>,
    pub(super) tyre_aspect_ratio_pct: Option<Spanned<f64>>,
    pub(super) rim_diameter_in: Option<Spanned<f64>>,
    pub(super) tyre_file: Option<Spanned<String>>,
    pub(super) spin_inertia_kg_m2: Option<Spanned<f64>>,
}
