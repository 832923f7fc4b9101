//! The build report: `<stem>.report.json` for programs, a table for people.

use serde::Serialize;

use crate::anatomy::Anatomy;
use crate::compute::Computed;
use crate::mesh::Defects;
use crate::model::{Joint, Model, Side};

#[derive(Serialize)]
struct Report<'a> {
    spec: String,
    variant: &'a str,
    model: String,
    constants: Constants,
    bones: Vec<BoneRow>,
    joints: Vec<JointRow>,
    meshes: Vec<MeshRow>,
    muscles: Vec<MuscleRow>,
    ligaments: Vec<LigamentRow>,
    ligament_groups: Vec<LigamentGroupRow>,
    totals: Vec<SideTotal>,
    anatomy: &'a Anatomy,
}

#[derive(Serialize)]
struct Constants {
    k_stress_pa: f64,
    muscle_density_kg_m3: f64,
    bone_density_kg_m3: f64,
}

#[derive(Serialize)]
struct BoneRow {
    name: String,
    side: &'static str,
    /// The volume mesh, relative to the report's folder.
    mesh: Option<String>,
    volume_m3: Option<f64>,
    mass_kg: f64,
    com_m: [f64; 3],
    /// Why a bone has no volume, when it has none.
    note: Option<&'static str>,
    source: String,
}

#[derive(Serialize)]
struct JointRow {
    name: String,
    #[serde(rename = "type")]
    kind: &'static str,
    bone: String,
    range_rad: f64,
}

#[derive(Serialize)]
struct MeshRow {
    file: String,
    source: String,
    mirrored: bool,
    before: Defects,
    actions: Vec<String>,
    after: Defects,
    closed: bool,
    volume_m3: Option<f64>,
}

#[derive(Serialize)]
struct MuscleRow {
    name: String,
    side: &'static str,
    volume_m3: f64,
    volume_source: String,
    /// Volume times the muscle density.
    mass_kg: f64,
    length_m: f64,
    pennation_rad: f64,
    pcsa_m2: f64,
    fmax_n: f64,
    fmax_estimated_n: f64,
    fmax_averaged_n: f64,
    length_range_m: [f64; 2],
    /// The source paper's EMF for this muscle, and our estimate over it.
    paper_fmax_n: Option<f64>,
    fmax_estimated_over_paper: Option<f64>,
    source: String,
}

#[derive(Serialize)]
struct LigamentRow {
    name: String,
    /// The anatomical ligament this tendon is a band of.
    ligament: String,
    side: &'static str,
    length_m: f64,
    slack_length_m: f64,
    stiffness_n_per_m: f64,
    damping_n_s_per_m: f64,
    source: String,
}

/// An anatomical ligament and the tendons of its bands.
#[derive(Serialize)]
struct LigamentGroupRow {
    name: String,
    side: &'static str,
    bands: Vec<String>,
}

#[derive(Serialize)]
struct SideTotal {
    side: &'static str,
    muscles: usize,
    fmax_total_n: f64,
    /// The paper's total over the same muscles, when it gives all of them.
    paper_fmax_total_n: Option<f64>,
}

/// The report as pretty JSON; `spec` and `model_file` as they should be shown.
pub fn json(c: &Computed, anatomy: &Anatomy, spec: &str, model_file: &str) -> Vec<u8> {
    let model = &c.model;
    let bones = model
        .bones
        .iter()
        .zip(&c.bones)
        .zip(&c.bone_meshes)
        .map(|((bone, mass), uses)| BoneRow {
            name: bone.name.clone(),
            side: bone.side.label(),
            mesh: uses.first().map(|&m| format!("meshes/{}.stl", c.meshes[m].name)),
            volume_m3: mass.volume_m3,
            mass_kg: mass.mass_kg,
            com_m: mass.com.into(),
            note: match (mass.volume_m3, &bone.joint) {
                (Some(_), _) => None,
                (None, Joint::Fixed) => Some("fixed bone: needs no volume"),
                (None, Joint::Ball { .. }) => Some("mass given in the spec; mesh not closed"),
            },
            source: bone.source.clone(),
        })
        .collect();
    let joints = model
        .ball_joints()
        .map(|(bone, name, range_rad)| JointRow {
            name: name.to_string(),
            kind: "ball",
            bone: model.bones[bone].name.clone(),
            range_rad,
        })
        .collect();
    let meshes = c
        .meshes
        .iter()
        .map(|m| MeshRow {
            file: format!("meshes/{}.stl", m.name),
            source: m.source.display().to_string(),
            mirrored: m.mirrored,
            before: m.repair.before.clone(),
            actions: m.repair.actions.iter().map(ToString::to_string).collect(),
            after: m.repair.after.clone(),
            closed: m.repair.closed,
            volume_m3: m.properties.as_ref().map(|p| p.volume),
        })
        .collect();
    let muscles = model
        .muscles
        .iter()
        .zip(&c.muscles)
        .map(|(m, n)| MuscleRow {
            name: m.name.clone(),
            side: m.side.label(),
            volume_m3: n.volume_m3,
            volume_source: n.volume_source.clone(),
            mass_kg: n.volume_m3 * model.constants.muscle_density_kg_m3,
            length_m: n.length_m,
            pennation_rad: m.pennation_rad,
            pcsa_m2: n.pcsa_m2,
            fmax_n: n.fmax_n,
            fmax_estimated_n: n.fmax_estimated_n,
            fmax_averaged_n: n.fmax_averaged_n,
            length_range_m: n.length_range_m,
            paper_fmax_n: m.paper_fmax_n,
            fmax_estimated_over_paper: m.paper_fmax_n.map(|p| n.fmax_estimated_n / p),
            source: m.source.clone(),
        })
        .collect();
    let ligaments = model
        .ligaments
        .iter()
        .zip(&c.ligaments)
        .map(|(l, n)| LigamentRow {
            name: l.name.clone(),
            ligament: l.anatomical_ligament.clone(),
            side: l.side.label(),
            length_m: n.length_m,
            slack_length_m: n.slack_length_m,
            stiffness_n_per_m: l.stiffness_n_per_m,
            damping_n_s_per_m: l.damping_n_s_per_m,
            source: l.source.clone(),
        })
        .collect();
    let ligament_groups = model
        .ligament_groups()
        .into_iter()
        .map(|g| LigamentGroupRow {
            name: g.name.to_string(),
            side: g.side.label(),
            bands: g.bands.iter().map(|&i| model.ligaments[i].name.clone()).collect(),
        })
        .collect();
    let report = Report {
        spec: spec.to_string(),
        variant: c.variant.label(),
        model: model_file.to_string(),
        constants: Constants {
            k_stress_pa: model.constants.k_stress_pa,
            muscle_density_kg_m3: model.constants.muscle_density_kg_m3,
            bone_density_kg_m3: model.constants.bone_density_kg_m3,
        },
        bones,
        joints,
        meshes,
        muscles,
        ligaments,
        ligament_groups,
        totals: side_totals(c),
        anatomy,
    };
    let mut bytes = serde_json::to_vec_pretty(&report).expect("report serialises");
    bytes.push(b'\n');
    bytes
}

fn side_totals(c: &Computed) -> Vec<SideTotal> {
    [Side::Right, Side::Left, Side::Center]
        .into_iter()
        .filter_map(|side| {
            let muscles: Vec<_> = c
                .model
                .muscles
                .iter()
                .zip(&c.muscles)
                .filter(|(m, _)| m.side == side)
                .collect();
            (!muscles.is_empty()).then(|| SideTotal {
                side: side.label(),
                muscles: muscles.len(),
                fmax_total_n: muscles.iter().map(|(_, n)| n.fmax_n).sum(),
                paper_fmax_total_n: muscles.iter().map(|(m, _)| m.paper_fmax_n).sum(),
            })
        })
        .collect()
}

/// The anatomy checks in a few lines: the worst distances and every failure.
pub fn anatomy_summary(anatomy: &Anatomy) -> String {
    use std::fmt::Write;
    let mut out = String::new();
    for role in ["attachment", "via"] {
        if let Some(p) = anatomy.worst(role) {
            let _ = writeln!(
                out,
                "worst {role}: `{}` of {} is {:.1} mm from `{}` (limit {:.0} mm)",
                p.site,
                p.tendon,
                p.distance_m * 1e3,
                p.bone,
                p.limit_m * 1e3
            );
        }
    }
    let deepest = anatomy.crossings.iter().max_by(|a, b| a.depth_m.total_cmp(&b.depth_m));
    match deepest {
        Some(c) => {
            let _ = writeln!(
                out,
                "deepest bone crossing: {} runs {:.1} mm deep inside `{}` (over {:.1} mm)",
                c.tendon,
                c.depth_m * 1e3,
                c.bone,
                c.inside_m * 1e3
            );
        }
        None => {
            let _ = writeln!(out, "no straight tendon segment passes through a bone");
        }
    }
    for w in &anatomy.wraps {
        let _ = writeln!(
            out,
            "wrap `{}` ({} of `{}`): {}",
            w.wrap,
            w.fit,
            w.bone,
            match (w.centre_offset_m, w.radius_ratio, w.axis_angle_deg) {
                (Some(d), Some(r), _) => format!(
                    "centre {:.1} mm from the joint centre, radius / fitted head radius {:.2}",
                    d * 1e3,
                    r
                ),
                (_, _, Some(a)) => format!("axis {a:.1} deg from the long axis"),
                _ => String::new(),
            }
        );
    }
    for skipped in &anatomy.skipped {
        let _ = writeln!(out, "not checked: {skipped}");
    }
    let failures = anatomy.failures();
    if !failures.is_empty() {
        let _ = writeln!(out, "{} anatomy check(s) failed:", failures.len());
        for f in failures {
            let _ = writeln!(out, "  {f}");
        }
    }
    out
}

/// A readable summary for the terminal.
pub fn table(c: &Computed, model_path: &str) -> String {
    use std::fmt::Write;
    let mut out = String::new();
    let model = &c.model;
    let _ = writeln!(out, "{} ({} variant) -> {model_path}", model.name, c.variant.label());
    let _ = writeln!(
        out,
        "\n{:<22} {:>12} {:>9} {:>9}  mesh",
        "bone", "volume cm3", "mass kg", "closed"
    );
    for ((bone, mass), uses) in model.bones.iter().zip(&c.bones).zip(&c.bone_meshes) {
        let closed = uses
            .first()
            .map_or("-", |&m| if c.meshes[m].repair.closed { "yes" } else { "no" });
        let volume = mass.volume_m3.map_or("-".to_string(), |v| format!("{:.2}", v * 1e6));
        let mesh = uses.first().map_or(String::new(), |&m| c.meshes[m].name.clone());
        let _ = writeln!(
            out,
            "{:<22} {:>12} {:>9.4} {:>9}  {mesh}",
            bone.name, volume, mass.mass_kg, closed
        );
    }
    let _ = writeln!(
        out,
        "\n{:<34} {:>10} {:>9} {:>7} {:>10} {:>10} {:>10} {:>9} {:>6}",
        "muscle", "volume cm3", "length m", "alpha", "PCSA cm2", "Fmax N", "averaged N", "paper N", "ratio"
    );
    for (m, n) in model.muscles.iter().zip(&c.muscles) {
        let (paper, ratio) = match m.paper_fmax_n {
            Some(p) => (format!("{p:.1}"), format!("{:.2}", n.fmax_estimated_n / p)),
            None => ("-".into(), "-".into()),
        };
        let _ = writeln!(
            out,
            "{:<34} {:>10.2} {:>9.4} {:>7.1} {:>10.3} {:>10.1} {:>10.1} {:>9} {:>6}",
            m.name,
            n.volume_m3 * 1e6,
            n.length_m,
            m.pennation_rad.to_degrees(),
            n.pcsa_m2 * 1e4,
            n.fmax_n,
            n.fmax_averaged_n,
            paper,
            ratio
        );
    }
    for total in side_totals(c) {
        let paper = total
            .paper_fmax_total_n
            .map_or(String::new(), |p| format!(" (paper {p:.1} N)"));
        let _ = writeln!(
            out,
            "{:<34} total Fmax {:.1} N over {} muscles{paper}",
            format!("side {}", total.side),
            total.fmax_total_n,
            total.muscles
        );
    }
    if !model.ligaments.is_empty() {
        let _ = writeln!(out, "\nligaments: {}", ligament_counts(model));
        let _ = writeln!(
            out,
            "{:<34} {:<34} {:>9} {:>9} {:>12}",
            "band (tendon)", "ligament", "length m", "slack m", "k N/m"
        );
        for (l, n) in model.ligaments.iter().zip(&c.ligaments) {
            let _ = writeln!(
                out,
                "{:<34} {:<34} {:>9.4} {:>9.4} {:>12.0}",
                l.name, l.anatomical_ligament, n.length_m, n.slack_length_m, l.stiffness_n_per_m
            );
        }
    }
    out
}

/// Anatomical ligaments and their bands per side, e.g. `side r 7 (9 bands), side l 7 (9 bands)`.
fn ligament_counts(model: &Model) -> String {
    let groups = model.ligament_groups();
    [Side::Right, Side::Left, Side::Center]
        .into_iter()
        .filter_map(|side| {
            let of_side: Vec<_> = groups.iter().filter(|g| g.side == side).collect();
            let bands: usize = of_side.iter().map(|g| g.bands.len()).sum();
            (!of_side.is_empty()).then(|| format!("side {} {} ({bands} bands)", side.label(), of_side.len()))
        })
        .collect::<Vec<_>>()
        .join(", ")
}
