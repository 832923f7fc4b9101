//! Spec composition (`extends`, replace, `remove`, `modify`) and fixed
//! forces (`fmax_n`): what the composed model holds, where errors point,
//! and the shipped paper-forces spec against the paper's Table III.

use std::fs;
use std::path::{Path, PathBuf};

use shoulder_build::{analyse, compute::Computed, Variant};

/// A mesh-free two-sided model: enough to compose and compute forces.
const BASE: &str = r#"name: base
mirror: {from: _r, to: _l}
defaults:
  joint: {damping: 0.1, armature: 0.001}
  ligament: {stiffness_n_per_m: 1000, slack_factor: 1.0}
  muscle: {pennation_deg: 0}
bones:
  - {name: trunk, parent: world, pos: [0, 0, 1], joint: {type: fixed}, mass_kg: 10, source: test}
  - {name: arm_r, parent: trunk, pos: [0, 0, 0.2], joint: {type: ball, name: shoulder_r, range_deg: 90}, mass_kg: 2, source: test}
sites:
  - {name: origin_r, bone: trunk, pos: [0.05, 0, 0.15], source: test}
  - {name: insertion_r, bone: arm_r, pos: [0.02, -0.1, 0], source: test}
  - {name: lig_a_r, bone: trunk, pos: [0, 0, 0.15], source: test}
  - {name: lig_b_r, bone: arm_r, pos: [0, 0, -0.02], source: test}
ligaments:
  - {name: capsule_r, path: [lig_a_r, lig_b_r], source: test}
muscles:
  - {name: lifter_r, path: [origin_r, insertion_r], volume: {volume_cm3: 100, source: test}, source: test}
  - {name: twister_r, path: [lig_a_r, insertion_r], volume: {volume_cm3: 40, source: test}, source: test}
"#;

struct Specs {
    _dir: tempfile::TempDir,
    root: PathBuf,
}

impl Specs {
    /// `files`: (relative path, text); `base.yaml` is [`BASE`] unless given.
    fn new(files: &[(&str, &str)]) -> Self {
        let dir = tempfile::tempdir().unwrap();
        let root = dir.path().to_path_buf();
        fs::write(root.join("base.yaml"), BASE).unwrap();
        for (path, text) in files {
            let path = root.join(path);
            fs::create_dir_all(path.parent().unwrap()).unwrap();
            fs::write(path, text).unwrap();
        }
        Specs { _dir: dir, root }
    }

    fn analyse(&self, spec: &str, variant: Variant) -> Computed {
        analyse(&self.root.join(spec), variant).unwrap_or_else(|e| panic!("{e}"))
    }

    /// The rendered errors of a spec that must not compose.
    fn errors(&self, spec: &str) -> String {
        let err = analyse(&self.root.join(spec), Variant::Default)
            .err()
            .unwrap_or_else(|| panic!("{spec} should be refused"));
        assert_eq!(err.exit_code(), 2, "{err}");
        err.to_string()
    }
}

fn muscle_names(c: &Computed) -> Vec<&str> {
    c.model.muscles.values().map(|m| m.name.as_str()).collect()
}

/// The Fmax of an anatomical muscle: the sum over its strands (one actuator for most).
fn fmax(c: &Computed, name: &str) -> f64 {
    let strands: Vec<f64> = c
        .model
        .muscles
        .iter()
        .filter(|(_, m)| m.anatomical_muscle == name)
        .map(|(id, _)| c.muscles[id].fmax_n)
        .collect();
    assert!(!strands.is_empty(), "no muscle `{name}`");
    strands.iter().sum()
}

#[test]
fn a_child_adds_replaces_and_removes_by_name() {
    let specs = Specs::new(&[(
        "child.yaml",
        r#"extends: base.yaml
name: child
remove: {muscles: [twister_r], ligaments: [capsule_r]}
sites:
  - {name: insertion_r, bone: arm_r, pos: [0.03, -0.12, 0], source: replaced}
  - {name: extra_r, bone: arm_r, pos: [0.0, -0.2, 0.01], source: added}
muscles:
  - {name: puller_r, path: [lig_a_r, extra_r], volume: {volume_cm3: 10, source: added}, source: added}
constants: {k_stress_pa: 3.0e5}
"#,
    )]);
    let c = specs.analyse("child.yaml", Variant::Default);
    assert_eq!(c.model.name, "child");
    assert_eq!(muscle_names(&c), ["lifter_r", "puller_r", "lifter_l", "puller_l"]);
    assert!(c.model.ligaments.is_empty());
    let site = |name: &str| c.model.sites.values().find(|s| s.name == name).unwrap();
    // replaced in place (second site, as in the base), added at the end
    let names: Vec<_> = c.model.sites.values().map(|s| s.name.as_str()).take(5).collect();
    assert_eq!(names, ["origin_r", "insertion_r", "lig_a_r", "lig_b_r", "extra_r"]);
    assert_eq!(site("insertion_r").source, "replaced");
    assert!((site("insertion_r").pos.x - 0.03).abs() < 1e-12);
    // keyed sections: the child's value over the base's, the rest kept
    assert_eq!(c.model.constants.k_stress_pa, 3.0e5);
    assert_eq!(c.model.bones.values().filter(|b| b.name.starts_with("arm")).count(), 2);
    // the base's own build still has what the child removed
    let base = specs.analyse("base.yaml", Variant::Default);
    assert_eq!(muscle_names(&base), ["lifter_r", "twister_r", "lifter_l", "twister_l"]);
}

#[test]
fn fixed_forces_replace_the_volume_estimate_and_are_averaged() {
    let specs = Specs::new(&[(
        "forces.yaml",
        r#"extends: base.yaml
name: forces
modify:
  muscles:
    - {name: lifter_r, fmax_n: 500, fmax_n_source: "a table"}
"#,
    )]);
    let base = specs.analyse("base.yaml", Variant::Default);
    let c = specs.analyse("forces.yaml", Variant::Default);
    assert_eq!(fmax(&c, "lifter_r"), 500.0);
    assert_eq!(fmax(&c, "lifter_l"), 500.0, "the mirrored twin keeps the fixed force");
    // the other muscle keeps k·PCSA, the same number as in the base
    assert_eq!(fmax(&c, "twister_r"), fmax(&base, "twister_r"));
    let lifter = c.model.muscles.values().find(|m| m.name == "lifter_r").unwrap();
    assert_eq!(lifter.fixed_fmax.as_ref().unwrap().source, "a table");
    let averaged = specs.analyse("forces.yaml", Variant::Averaged);
    let mean = (500.0 + fmax(&base, "twister_r")) / 2.0;
    for name in ["lifter_r", "twister_r", "lifter_l", "twister_l"] {
        assert!((fmax(&averaged, name) - mean).abs() < 1e-9, "{name}");
    }
}

#[test]
fn a_fixed_force_needs_its_source() {
    let specs = Specs::new(&[(
        "forces.yaml",
        "extends: base.yaml\nname: forces\nmodify:\n  muscles:\n    - {name: lifter_r, fmax_n: 500}\n",
    )]);
    let err = specs.errors("forces.yaml");
    assert!(err.contains("`fmax_n` needs its `fmax_n_source`"), "{err}");
    assert!(err.contains("forces.yaml:5:32"), "{err}");
}

#[test]
fn an_implausible_fixed_force_is_refused_where_written() {
    let specs = Specs::new(&[(
        "forces.yaml",
        "extends: base.yaml\nname: forces\nmodify:\n  muscles:\n    - {name: lifter_r, fmax_n: 5.0e5, fmax_n_source: x}\n",
    )]);
    let err = specs.errors("forces.yaml");
    assert!(err.contains("fmax_n") && err.contains("forces.yaml:5:32"), "{err}");
}

#[test]
fn errors_in_the_child_point_at_the_child() {
    let specs = Specs::new(&[(
        "child.yaml",
        "extends: base.yaml\nname: child\nmuscles:\n  - {name: new_r, path: [origin_r, nowhere_r], volume: {volume_cm3: 5, source: x}, source: x}\n",
    )]);
    let err = specs.errors("child.yaml");
    assert!(err.contains("nowhere_r"), "{err}");
    assert!(err.contains("child.yaml:4:"), "{err}");
    assert!(!err.contains("base.yaml"), "{err}");
}

#[test]
fn errors_in_the_parent_point_at_the_parent() {
    let broken = BASE.replace("path: [origin_r, insertion_r]", "path: [origin_r, missing_r]");
    let specs = Specs::new(&[
        ("specs/base.yaml", &broken),
        (
            "specs/child.yaml",
            "extends: base.yaml\nname: child\nconstants: {k_stress_pa: 3.0e5}\n",
        ),
    ]);
    let err = specs.errors("specs/child.yaml");
    let line = broken.lines().position(|l| l.contains("missing_r")).unwrap() + 1;
    assert!(err.contains(&format!("base.yaml:{line}:")), "{err}");
    assert!(err.contains("missing_r"), "{err}");
    // the quoted line is the parent's
    assert!(err.contains("{name: lifter_r"), "{err}");
}

#[test]
fn yaml_errors_of_the_parent_point_at_the_parent() {
    let specs = Specs::new(&[
        ("p/base.yaml", "name: base\nbones: [\n"),
        ("child.yaml", "extends: p/base.yaml\nname: child\n"),
    ]);
    let err = specs.errors("child.yaml");
    assert!(err.contains("p/base.yaml:2:"), "{err}");
}

#[test]
fn the_parent_may_live_in_another_folder() {
    // the child's `extends` is relative to the child; the base's values keep working
    let specs = Specs::new(&[
        ("lib/base.yaml", BASE),
        ("variants/child.yaml", "extends: ../lib/base.yaml\nname: child\n"),
    ]);
    let c = specs.analyse("variants/child.yaml", Variant::Default);
    assert_eq!(muscle_names(&c).len(), 4);
}

#[test]
fn a_cycle_of_extends_is_located() {
    let specs = Specs::new(&[
        ("a.yaml", "extends: b.yaml\nname: a\n"),
        ("b.yaml", "extends: a.yaml\nname: b\n"),
    ]);
    let err = specs.errors("a.yaml");
    assert!(
        err.contains("`extends` makes a cycle: a.yaml -> b.yaml -> a.yaml"),
        "{err}"
    );
    assert!(err.contains("b.yaml:1:10"), "{err}");
}

#[test]
fn extending_a_missing_spec_is_located() {
    let specs = Specs::new(&[("child.yaml", "name: child\nextends: nothere.yaml\n")]);
    let err = specs.errors("child.yaml");
    assert!(err.contains("nothere.yaml") && err.contains("child.yaml:2:10"), "{err}");
}

#[test]
fn removing_or_modifying_a_missing_name_suggests_the_closest() {
    let specs = Specs::new(&[(
        "child.yaml",
        "extends: base.yaml\nname: child\nremove: {muscles: [liftr_r]}\nmodify:\n  muscles:\n    - {name: twistr_r, fmax_n: 10, fmax_n_source: x}\n",
    )]);
    let err = specs.errors("child.yaml");
    assert!(err.contains("the extended spec has no muscle `liftr_r`"), "{err}");
    assert!(err.contains("did you mean `lifter_r`?"), "{err}");
    assert!(err.contains("child.yaml:3:20"), "{err}");
    assert!(
        err.contains("did you mean `twister_r`?") && err.contains("child.yaml:6:14"),
        "{err}"
    );
}

#[test]
fn removing_and_giving_the_same_name_is_refused() {
    let specs = Specs::new(&[(
        "child.yaml",
        "extends: base.yaml\nname: child\nremove: {sites: [origin_r]}\nsites:\n  - {name: origin_r, bone: trunk, pos: [0, 0, 0.1], source: x}\n",
    )]);
    let err = specs.errors("child.yaml");
    assert!(err.contains("both removed and given again"), "{err}");
}

#[test]
fn a_spec_without_bones_that_extends_nothing_is_refused() {
    let specs = Specs::new(&[("lonely.yaml", "name: lonely\n")]);
    assert!(specs
        .errors("lonely.yaml")
        .contains("has no `bones`, nor has any spec it extends"));
}

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

/// Table III of the paper (EMF column), in its row order, by our muscle names.
const TABLE_III_EMF: [(&str, f64); 20] = [
    ("pectoralis_major_sternocostal", 445.0),
    ("pectoralis_minor", 23.0),
    ("subscapularis", 417.0),
    ("infraspinatus", 140.0),
    ("teres_major", 98.5),
    ("teres_minor", 79.6),
    ("serratus_anterior", 40.0),
    ("pectoralis_major_clavicular", 176.0),
    ("latissimus_dorsi", 197.0),
    ("deltoid_spinal", 32.6),
    ("deltoid_acromial", 32.4),
    ("deltoid_clavicular", 118.0),
    ("supraspinatus", 146.0),
    ("platysma", 799.0),
    ("levator_scapulae", 22.2),
    ("rhomboid_minor", 35.2),
    ("rhomboid_major", 30.0),
    ("trapezius_descending", 2626.0),
    ("trapezius_transverse", 32.1),
    ("trapezius_ascending", 48.2),
];

#[test]
fn the_paper_forces_spec_reproduces_table_iii() {
    assert!(repo("meshes").is_dir(), "meshes/ is missing: run `make setup` first");
    let spec = repo("specs/shoulder-paper-forces.yaml");
    let estimated = analyse(&spec, Variant::Default).unwrap_or_else(|e| panic!("{e}"));
    let averaged = analyse(&spec, Variant::Averaged).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(estimated.model.muscle_groups().len(), 40);
    for side in ["r", "l"] {
        for (muscle, emf) in TABLE_III_EMF {
            let name = format!("{muscle}_{side}");
            // serratus anterior's 40.0 N and subscapularis's 417.0 N are split over their three strands,
            // each share rounded to 1 mN
            assert!(
                (fmax(&estimated, &name) - emf).abs() < 1e-9 * emf.max(1.0) + 1e-6,
                "{name}: {}",
                fmax(&estimated, &name)
            );
            // Table III's AMF column: 276.9 N (5537.8 N / 20), one decimal as printed
            assert!(
                (fmax(&averaged, &name) - 276.9).abs() < 0.05,
                "{name}: {}",
                fmax(&averaged, &name)
            );
        }
    }
    assert!(estimated.model.muscles.values().all(|m| m.fixed_fmax.is_some()));
}

/// The default spec's `paper_fmax_n` (the report's comparison column) carries the same Table III rows,
/// a muscle of several strands split over them so that its strands add up to its row.
#[test]
fn the_default_specs_paper_column_is_table_iii() {
    let computed = analyse(&repo("specs/shoulder.yaml"), Variant::Default).unwrap_or_else(|e| panic!("{e}"));
    for side in ["r", "l"] {
        for (muscle, emf) in TABLE_III_EMF {
            let name = format!("{muscle}_{side}");
            let strands: Vec<Option<f64>> = computed
                .model
                .muscles
                .values()
                .filter(|m| m.anatomical_muscle == name)
                .map(|m| m.paper_fmax_n)
                .collect();
            assert!(!strands.is_empty(), "no muscle `{name}`");
            assert!(
                strands.iter().all(Option::is_some),
                "{name}: a strand without paper_fmax_n"
            );
            let total: f64 = strands.iter().flatten().sum();
            assert!((total - emf).abs() < 1e-6, "{name}: {total}");
        }
    }
}

/// `lifter_r` given cited fibre lengths by a child spec.
const FIBRE: &str = r#"extends: base.yaml
name: fibres
modify:
  muscles:
    - name: lifter_r
      fibre_length: {optimal_m: 0.08, optimal_source: "a cadaver table", reference_normalized: 1.2, reference_source: "a peer model"}
"#;

#[test]
fn cited_fibre_lengths_place_the_operating_range() {
    use shoulder_build::compute::normalized_length;
    let specs = Specs::new(&[("fibres.yaml", FIBRE)]);
    let base = specs.analyse("base.yaml", Variant::Default);
    let c = specs.analyse("fibres.yaml", Variant::Default);
    let at = |c: &Computed, name: &str| {
        let (id, m) = c.model.muscles.iter().find(|(_, m)| m.name == name).unwrap();
        (m.clone(), c.muscles[id].clone())
    };
    for name in ["lifter_r", "lifter_l"] {
        let (m, n) = at(&c, name);
        let [lo, hi] = n.length_range_m;
        let range = m.hill.range;
        // MuJoCo's L0 is the optimal fibre length and the reference path maps to the cited 1.2 ...
        assert!(
            ((hi - lo) / (range[1] - range[0]) - 0.08).abs() < 1e-12,
            "{name}: L0 {}",
            (hi - lo) / 0.3
        );
        assert!(
            (normalized_length(n.length_m, n.length_range_m, range) - 1.2).abs() < 1e-12,
            "{name}"
        );
        // ... so one optimal length more path is one more unit of L
        assert!(
            (normalized_length(n.length_m + 0.08, n.length_range_m, range) - 2.2).abs() < 1e-12,
            "{name}"
        );
        // the joint-range span is still computed, the same as the base's range
        let (_, b) = at(&base, name);
        assert_eq!(n.length_span_m, b.length_range_m, "{name}");
        assert_ne!(n.length_range_m, b.length_range_m, "{name}");
        assert_eq!(
            m.fibre.as_ref().unwrap().reference_source,
            "a peer model",
            "{name}: the twin keeps the sources"
        );
    }
    assert_eq!(at(&c, "lifter_l").1.length_range_m, at(&c, "lifter_r").1.length_range_m);
    // a muscle without `fibre_length` keeps the joint-range convention, number for number
    assert_eq!(
        at(&c, "twister_r").1.length_range_m,
        at(&base, "twister_r").1.length_range_m
    );
    assert!(at(&c, "twister_r").0.fibre.is_none());
}

#[test]
fn a_fibre_length_needs_all_its_keys_and_sources() {
    let without = FIBRE.replace(", reference_source: \"a peer model\"", "");
    let empty = FIBRE.replace("\"a cadaver table\"", "\" \"");
    let specs = Specs::new(&[("without.yaml", &without), ("empty.yaml", &empty)]);
    let err = specs.errors("without.yaml");
    assert!(err.contains("reference_source"), "{err}");
    let err = specs.errors("empty.yaml");
    assert!(
        err.contains("fibre_length.optimal_source") && err.contains("empty.yaml:6"),
        "{err}"
    );
}

#[test]
fn an_implausible_fibre_length_is_refused_where_written() {
    // 8 for 0.08: a length in cm, refused at the value
    let cm = FIBRE.replace("optimal_m: 0.08", "optimal_m: 8");
    let far = FIBRE.replace("reference_normalized: 1.2", "reference_normalized: 12");
    let specs = Specs::new(&[("cm.yaml", &cm), ("far.yaml", &far)]);
    let err = specs.errors("cm.yaml");
    assert!(
        err.contains("fibre_length.optimal_m") && err.contains("cm.yaml:6:"),
        "{err}"
    );
    let err = specs.errors("far.yaml");
    assert!(
        err.contains("fibre_length.reference_normalized") && err.contains("far.yaml:6:"),
        "{err}"
    );
}

/// The shipped fibre-length spec: every muscle with a peer (all but platysma) cites its fibre lengths,
/// its optimal length is the AMMR l_opt its volume source states, and MuJoCo's L at the reference is the
/// cited normalized length; Fmax and paths stay the default's.
#[test]
fn the_fibre_length_spec_places_every_peer_muscle_by_its_fibres() {
    use shoulder_build::compute::normalized_length;
    assert!(repo("meshes").is_dir(), "meshes/ is missing: run `make setup` first");
    let c = analyse(&repo("specs/shoulder-fibre-lengths.yaml"), Variant::Default).unwrap_or_else(|e| panic!("{e}"));
    let base = analyse(&repo("specs/shoulder.yaml"), Variant::Default).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(c.model.muscles.len(), base.model.muscles.len());
    for ((id, m), b) in c.model.muscles.iter().zip(base.muscles.values()) {
        let n = &c.muscles[id];
        assert_eq!(n.fmax_n, b.fmax_n, "{}", m.name);
        assert_eq!(n.length_m, b.length_m, "{}", m.name);
        let Some(f) = &m.fibre else {
            assert!(m.name.starts_with("platysma"), "{} has no fibre_length", m.name);
            assert_eq!(n.length_range_m, b.length_range_m, "{}", m.name);
            continue;
        };
        let stated = format!("l_opt {} m", f.optimal_m);
        assert!(
            n.volume_source.contains(&stated),
            "{}: volume source does not state {stated}",
            m.name
        );
        let ell = normalized_length(n.length_m, n.length_range_m, m.hill.range);
        assert!((ell - f.reference_normalized).abs() < 1e-12, "{}: {ell}", m.name);
        assert!(!f.reference_source.is_empty() && !f.optimal_source.is_empty());
    }
}
