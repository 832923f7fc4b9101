//! Issue 14: one test per reliability defect (each failed before the fix),
//! and fault injection into the publishing step through its test seam
//! (`SHOULDER_BUILD_TEST_FAULT`, see src/output.rs).

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

#[path = "../benches/support/via_points.rs"]
mod via_points;

const BIN: &str = env!("CARGO_BIN_EXE_shoulder-build");
const ROOT: &str = env!("CARGO_MANIFEST_DIR");
/// No input may keep a build busy for long; generous for a loaded 2-core CI machine.
const DEADLINE: Duration = Duration::from_secs(60);

fn default_spec() -> String {
    fs::read_to_string(Path::new(ROOT).join("specs/shoulder.yaml")).unwrap()
}

/// A copy of the project's spec and meshes in a temporary folder.
struct Project {
    dir: tempfile::TempDir,
}

impl Project {
    fn new(spec: &str) -> Project {
        let dir = tempfile::tempdir().unwrap();
        fs::create_dir_all(dir.path().join("specs")).unwrap();
        fs::create_dir_all(dir.path().join("meshes")).unwrap();
        for entry in fs::read_dir(Path::new(ROOT).join("meshes")).unwrap() {
            let entry = entry.unwrap();
            if entry.path().extension().is_some_and(|e| e == "stl") {
                fs::copy(entry.path(), dir.path().join("meshes").join(entry.file_name())).unwrap();
            }
        }
        fs::write(dir.path().join("specs/shoulder.yaml"), spec).unwrap();
        Project { dir }
    }

    fn path(&self, relative: &str) -> PathBuf {
        self.dir.path().join(relative)
    }

    fn command(&self, args: &[&str]) -> Command {
        let mut command = Command::new(BIN);
        command.args(args).current_dir(self.dir.path());
        command.stdout(Stdio::piped()).stderr(Stdio::piped());
        command
    }

    fn run(&self, args: &[&str]) -> Output {
        run_bounded(self.command(args).spawn().unwrap())
    }

    fn build(&self, out: &str) -> Output {
        self.run(&["specs/shoulder.yaml", "--out", out, "--quiet"])
    }
}

/// Wait for a child, failing the test (and killing it) past [`DEADLINE`].
fn run_bounded(mut child: Child) -> Output {
    let start = Instant::now();
    loop {
        if child.try_wait().unwrap().is_some() {
            return child.wait_with_output().unwrap();
        }
        if start.elapsed() > DEADLINE {
            child.kill().unwrap();
            panic!("no answer within {DEADLINE:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// The command failed as bad input (exit 2) with every fragment in its message.
fn refused(o: &Output, fragments: &[&str]) {
    let text = stderr(o);
    assert_eq!(o.status.code(), Some(2), "expected exit 2, stderr:\n{text}");
    for f in fragments {
        assert!(text.contains(f), "message lacks {f:?}:\n{text}");
    }
}

fn ok(o: &Output) {
    assert_eq!(o.status.code(), Some(0), "expected exit 0, stderr:\n{}", stderr(o));
}

fn check_spec(spec: &str, fragments: &[&str]) {
    let p = Project::new(spec);
    refused(&p.run(&["check", "specs/shoulder.yaml"]), fragments);
}

/// The spec with the `pos` of site `name` replaced.
fn site_at(name: &str, pos: &str) -> String {
    let spec = default_spec();
    let start = spec.find(&format!("{{name: {name}, ")).unwrap();
    let pos_at = start + spec[start..].find("pos: [").unwrap() + "pos: [".len();
    let end = pos_at + spec[pos_at..].find(']').unwrap();
    format!("{}{pos}{}", &spec[..pos_at], &spec[end..])
}

fn line_of(spec: &str, needle: &str) -> usize {
    spec[..spec.find(needle).unwrap()].matches('\n').count() + 1
}

/// Every file under `dir`, relative, with its bytes.
fn tree(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    fn walk(base: &Path, dir: &Path, out: &mut Vec<(PathBuf, Vec<u8>)>) {
        for entry in fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                walk(base, &path, out);
            } else {
                out.push((path.strip_prefix(base).unwrap().to_path_buf(), fs::read(&path).unwrap()));
            }
        }
    }
    let mut out = Vec::new();
    walk(dir, dir, &mut out);
    out.sort();
    out
}

/// Names in `dir` that a build's staging left behind.
fn leftovers(dir: &Path) -> Vec<String> {
    fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains(".stage-") || n.contains(".old-") || n.contains(".tmp-"))
        .collect()
}

// ---------------------------------------------------------------- 1. hangs

#[test]
fn far_site_is_refused_quickly_and_located() {
    let spec = site_at("deltoid_clavicular_via1_r", "0.013154, 1e6, 0.003040");
    let line = line_of(&spec, "1e6, 0.003040");
    check_spec(
        &spec,
        &[
            "site pos has a component 1e6 m, out of range",
            &format!("shoulder.yaml:{line}:"),
        ],
    );
}

#[test]
fn far_bone_is_refused_quickly_and_located() {
    let spec = default_spec().replace("pos: [-0.00955, -0.034, 0.009]", "pos: [-0.00955, 4.29e9, 0.009]");
    let line = line_of(&spec, "4.29e9");
    check_spec(
        &spec,
        &["bone pos has a component 4.29e9 m", &format!("shoulder.yaml:{line}:")],
    );
}

#[test]
fn two_thousand_via_points_build() {
    let spec = via_points::spec_with_via_points(&default_spec(), 2000);
    let p = Project::new(&spec);
    ok(&p.build("out"));
    let xml = fs::read_to_string(p.path("out/shoulder.xml")).unwrap();
    assert!(xml.contains("dcv2000_r"));
}

// ------------------------------------------- 2. exit 0 for models MuJoCo refuses

#[test]
fn huge_weld_tolerance_is_refused() {
    let spec = default_spec().replace("weld_tolerance_m: 1.0e-9", "weld_tolerance_m: 1e308");
    check_spec(&spec, &["weld_tolerance_m = 1e308 is out of range", "shoulder.yaml:"]);
}

#[test]
fn absurd_masses_are_refused() {
    for mass in ["1e308", "5e-324"] {
        let spec = default_spec().replace("mass_kg: 0.156", &format!("mass_kg: {mass}"));
        check_spec(&spec, &["mass_kg = ", "is out of range", "shoulder.yaml:"]);
    }
}

#[test]
fn huge_volume_is_refused() {
    let spec = default_spec().replace("volume_cm3: 76.296", "volume_cm3: 1e308");
    check_spec(&spec, &["volume_cm3 = 1e308 is out of range", "shoulder.yaml:"]);
}

#[test]
fn nul_in_a_name_is_refused() {
    let spec = default_spec().replace("name: clavicle_r\n", "name: \"clavi\\0cle_r\"\n");
    check_spec(&spec, &["bone name", "'\\0'", "shoulder.yaml:"]);
}

/// A binary STL of these triangles.
fn binary_stl(triangles: &[[[f32; 3]; 3]]) -> Vec<u8> {
    let mut bytes = vec![0u8; 80];
    bytes.extend((triangles.len() as u32).to_le_bytes());
    for t in triangles {
        bytes.extend([0u8; 12]);
        for c in t.iter().flatten() {
            bytes.extend(c.to_le_bytes());
        }
        bytes.extend([0u8; 2]);
    }
    bytes
}

#[test]
fn meshes_that_repair_leaves_empty_or_flat_are_refused() {
    let tetra: [[[f32; 3]; 3]; 4] = [
        [[0.0, 0.0, 0.0], [0.0, 0.1, 0.0], [0.1, 0.0, 0.0]],
        [[0.0, 0.0, 0.0], [0.1, 0.0, 0.0], [0.0, 0.0, 0.1]],
        [[0.0, 0.0, 0.0], [0.0, 0.0, 0.1], [0.0, 0.1, 0.0]],
        [[0.1, 0.0, 0.0], [0.0, 0.1, 0.0], [0.0, 0.0, 0.1]],
    ];
    let scaled: Vec<[[f32; 3]; 3]> = tetra.iter().map(|t| t.map(|v| v.map(|c| c * 1e-30))).collect();
    let cases: Vec<(&str, Vec<[[f32; 3]; 3]>)> = vec![
        (
            "zero-area",
            vec![[[0.0, 0.0, 0.0], [0.05, 0.0, 0.0], [0.1, 0.0, 0.0]]; 10],
        ),
        ("one point", vec![[[0.01, 0.01, 0.01]; 3]; 4]),
        (
            "collinear",
            (0..8)
                .map(|k| {
                    let x = k as f32 * 0.01;
                    [[x, 0.0, 0.0], [x + 0.01, 0.0, 0.0], [x + 0.02, 0.0, 0.0]]
                })
                .collect(),
        ),
        ("scaled by 1e-30", scaled),
    ];
    for (what, triangles) in cases {
        let p = Project::new(&default_spec());
        fs::write(p.path("meshes/clavicle.stl"), binary_stl(&triangles)).unwrap();
        let o = p.build("out");
        assert_eq!(o.status.code(), Some(2), "{what}: {}", stderr(&o));
        assert!(
            stderr(&o).contains("mesh file specs/../meshes/clavicle.stl"),
            "{what}: {}",
            stderr(&o)
        );
        assert!(!p.path("out").exists(), "{what}: something was written");
    }
}

#[test]
fn mesh_over_mujocos_face_limit_is_refused() {
    let p = Project::new(&default_spec());
    let triangle = [[0.0f32, 0.0, 0.0], [0.01, 0.0, 0.0], [0.0, 0.01, 0.0]];
    fs::write(p.path("meshes/clavicle.stl"), binary_stl(&vec![triangle; 200_001])).unwrap();
    refused(
        &p.build("out"),
        &[
            "meshes/clavicle.stl",
            "200001 triangles; MuJoCo's STL reader takes at most 200000",
        ],
    );
}

// ----------------------------------------------------- 3. publishing as one step

#[test]
fn failed_switch_leaves_old_output_and_no_staging() {
    let p = Project::new(&default_spec());
    ok(&p.build("out"));
    let before = tree(&p.path("out"));
    let spec = default_spec().replace("mass_kg: 0.156", "mass_kg: 0.2");
    fs::write(p.path("specs/shoulder.yaml"), spec).unwrap();
    let o = run_bounded(
        p.command(&["specs/shoulder.yaml", "--out", "out", "--quiet"])
            .env("SHOULDER_BUILD_TEST_FAULT", "fail-switch")
            .spawn()
            .unwrap(),
    );
    refused(&o, &["injected failure of the switch"]);
    assert!(tree(&p.path("out")) == before, "the old output changed");
    assert_eq!(leftovers(p.dir.path()), Vec::<String>::new());
}

#[test]
fn killed_build_leaves_old_output_and_the_next_cleans_up() {
    let p = Project::new(&default_spec());
    ok(&p.build("out"));
    let before = tree(&p.path("out"));
    let mut child = p
        .command(&["specs/shoulder.yaml", "--out", "out", "--quiet"])
        .env("SHOULDER_BUILD_TEST_FAULT", "pause-before-switch:30000")
        .spawn()
        .unwrap();
    let start = Instant::now();
    while leftovers(p.dir.path()).is_empty() {
        assert!(start.elapsed() < DEADLINE, "the build never staged its output");
        std::thread::sleep(Duration::from_millis(20));
    }
    std::thread::sleep(Duration::from_millis(200));
    child.kill().unwrap(); // SIGKILL
    child.wait().unwrap();
    assert!(tree(&p.path("out")) == before, "the old output changed");
    assert!(
        !leftovers(p.dir.path()).is_empty(),
        "the kill came too late to test anything"
    );
    ok(&p.build("out"));
    assert_eq!(
        leftovers(p.dir.path()),
        Vec::<String>::new(),
        "stale staging not cleaned"
    );
    assert!(tree(&p.path("out")) == before);
}

#[test]
fn concurrent_builds_publish_one_complete_output() {
    let p = Project::new(&default_spec());
    let other = default_spec().replace("mass_kg: 0.156", "mass_kg: 0.2");
    fs::write(p.path("specs/other.yaml"), &other).unwrap();
    // References: each spec built alone.
    ok(&p.build("ref_a"));
    ok(&p.run(&["specs/other.yaml", "--out", "ref_b", "--quiet"]));
    let spawn = |spec: &str| {
        p.command(&[spec, "--out", "out", "--quiet"])
            .env("SHOULDER_BUILD_TEST_FAULT", "pause-before-switch:300")
            .spawn()
            .unwrap()
    };
    let (a, b) = (spawn("specs/shoulder.yaml"), spawn("specs/other.yaml"));
    ok(&run_bounded(a));
    ok(&run_bounded(b));
    // Both models live in the folder, each complete and from its own build.
    let out = tree(&p.path("out"));
    for (reference, stem) in [("ref_a", "shoulder"), ("ref_b", "other")] {
        for (relative, bytes) in tree(&p.path(reference)) {
            let ours = relative.starts_with("meshes") || relative.to_string_lossy().starts_with(&format!("{stem}."));
            if ours {
                let found = out.iter().find(|(r, _)| *r == relative).map(|(_, b)| b);
                assert!(found == Some(&bytes), "{} differs from {reference}", relative.display());
            }
        }
    }
    assert_eq!(leftovers(p.dir.path()), Vec::<String>::new());
}

#[test]
fn unused_old_files_do_not_survive_and_other_variants_do() {
    let p = Project::new(&default_spec());
    ok(&p.build("out"));
    ok(&p.run(&[
        "specs/shoulder.yaml",
        "--out",
        "out",
        "--variant",
        "averaged",
        "--quiet",
    ]));
    fs::write(p.path("out/meshes/stale.stl"), b"old").unwrap();
    fs::write(p.path("out/shoulder.validation.json"), b"{}").unwrap();
    fs::write(p.path("out/shoulder.xml.tmp-12345"), b"left by a crash").unwrap();
    ok(&p.build("out"));
    assert!(
        !p.path("out/meshes/stale.stl").exists(),
        "a mesh no model uses survived"
    );
    assert!(
        p.path("out/shoulder-averaged.xml").is_file(),
        "the other variant was dropped"
    );
    assert!(p.path("out/meshes/clavicle.stl").is_file());
    assert!(
        p.path("out/shoulder.validation.json").is_file(),
        "another tool's file was dropped"
    );
}

#[test]
fn foreign_folder_is_not_replaced() {
    let p = Project::new(&default_spec());
    fs::create_dir_all(p.path("notes")).unwrap();
    fs::write(p.path("notes/todo.txt"), b"keep me").unwrap();
    refused(&p.build("notes"), &["not a shoulder-build output folder"]);
    assert_eq!(fs::read(p.path("notes/todo.txt")).unwrap(), b"keep me");
}

// ----------------------------------------------------- 4. inputs never overwritten

#[test]
fn output_folder_holding_the_inputs_is_refused() {
    let p = Project::new(&default_spec());
    let meshes_before = tree(&p.path("meshes"));
    for out in [".", "meshes", "specs"] {
        refused(&p.build(out), &["contains the input", "choose another --out"]);
    }
    assert!(tree(&p.path("meshes")) == meshes_before, "an input mesh changed");
    assert_eq!(leftovers(p.dir.path()), Vec::<String>::new());
}

// ------------------------------------------------------------ 5. smaller defects

#[test]
fn long_source_line_is_not_echoed_whole() {
    let long = "x".repeat(1_000_000);
    let spec = default_spec().replacen(
        "deltoid_clavicular_via1_r, deltoid_clavicular_insertion_r]",
        &format!("{long}, deltoid_clavicular_insertion_r]"),
        1,
    );
    let p = Project::new(&spec);
    let o = p.run(&["check", "specs/shoulder.yaml"]);
    assert_eq!(o.status.code(), Some(2), "{}", &stderr(&o)[..500.min(o.stderr.len())]);
    assert!(o.stderr.len() < 4_000, "{} bytes on stderr", o.stderr.len());
}

#[test]
fn site_at_1e308_is_out_of_range_not_zero_length() {
    let spec = site_at("deltoid_clavicular_via1_r", "1e308, 0, 0");
    let p = Project::new(&spec);
    let o = p.run(&["check", "specs/shoulder.yaml"]);
    refused(&o, &["out of range"]);
    assert!(!stderr(&o).contains("zero length"), "{}", stderr(&o));
}

#[test]
fn spec_through_a_symlink_finds_meshes_next_to_the_real_file() {
    let p = Project::new(&default_spec());
    // From the link's folder `../meshes` is links/meshes, which does not exist.
    fs::create_dir_all(p.path("links/deep")).unwrap();
    std::os::unix::fs::symlink("../../specs/shoulder.yaml", p.path("links/deep/shoulder.yaml")).unwrap();
    ok(&p.run(&["links/deep/shoulder.yaml", "--out", "out", "--quiet"]));
    let report = fs::read_to_string(p.path("out/shoulder.report.json")).unwrap();
    assert!(report.contains("\"source\": \"../meshes/clavicle.stl\""), "{report}");
}

#[test]
fn output_bytes_do_not_depend_on_how_the_spec_path_is_typed() {
    let p = Project::new(&default_spec());
    let absolute = p.path("specs/shoulder.yaml");
    ok(&p.build("out_relative"));
    ok(&p.run(&[absolute.to_str().unwrap(), "--out", "out_absolute", "--quiet"]));
    ok(&p.run(&["./specs/../specs/shoulder.yaml", "--out", "out_dotted", "--quiet"]));
    let reference = tree(&p.path("out_relative"));
    assert!(tree(&p.path("out_absolute")) == reference);
    assert!(tree(&p.path("out_dotted")) == reference);
}

#[test]
fn fifo_and_devices_are_refused_as_spec() {
    let p = Project::new(&default_spec());
    let fifo = p.path("specs/fifo.yaml");
    assert!(Command::new("mkfifo").arg(&fifo).status().unwrap().success());
    for spec in [fifo.to_str().unwrap(), "/dev/zero"] {
        refused(&p.run(&["check", spec]), &["is not a regular file"]);
    }
}

#[test]
fn out_of_range_pennation_side_site_and_mesh_placement_are_refused() {
    let spec = default_spec();
    let negative = spec.replacen("pennation_deg: 5.0", "pennation_deg: -5.0", 1);
    check_spec(&negative, &["pennation_deg = -5 is out of range", "shoulder.yaml:"]);
    let default = spec.replace("    pennation_deg: 0\n", "    pennation_deg: -1\n");
    check_spec(&default, &["pennation_deg = -1 is out of range", "shoulder.yaml:"]);
    let side = site_at("deltoid_clavicular_side1_r", "1e23, 0, 0");
    check_spec(&side, &["site pos has a component 1e23 m", "shoulder.yaml:"]);
    let mesh = spec.replace(
        "{file: thoracic7_s.stl, pos: [-0.064,",
        "{file: thoracic7_s.stl, pos: [4e9,",
    );
    check_spec(&mesh, &["mesh pos has a component 4e9 m", "shoulder.yaml:"]);
    let pivot = spec.replace("role: glenohumeral}", "pivot: [0, 9, 0], role: glenohumeral}");
    // located at the GH joint's own line of the spec
    let line = 1 + spec.lines().position(|l| l.contains("role: glenohumeral}")).unwrap();
    check_spec(
        &pivot,
        &["joint pivot has a component 9 m", &format!("shoulder.yaml:{line}:")],
    );
}

/// The humeral head sphere is checked against where the GH joint turns (its pivot), not the bone origin:
/// moved 10 mm off the sphere's centre the pivot fails the head check, placed on it the check passes.
#[test]
fn the_head_sphere_is_checked_against_the_joint_pivot() {
    let gh = |pivot: &str| {
        default_spec().replace(
            "role: glenohumeral}",
            &format!("pivot: [{pivot}], role: glenohumeral}}"),
        )
    };
    check_spec(
        &gh("0.0104, -0.0012, 0.0024"),
        &["humeral_head_r", "10.0 mm from the joint centre"],
    );
    ok(&Project::new(&gh("0.0004, -0.0012, 0.0024")).run(&["check", "specs/shoulder.yaml"]));
}

#[test]
fn ascii_stl_with_a_high_byte_is_read_as_ascii() {
    let p = Project::new(&default_spec());
    let mut text = b"solid clavicle\n  facet normal 0 0 1\n    outer loop\n".to_vec();
    text[8] = 0xFF;
    text.extend(b"      vertex 0 0 0\n      vertex 1 0 0\n      vertex 0 1 0\n    endloop\n  endfacet\nendsolid\n");
    fs::write(p.path("meshes/clavicle.stl"), text).unwrap();
    let o = p.build("out");
    refused(&o, &["meshes/clavicle.stl", "ASCII STL"]);
    assert!(!stderr(&o).contains("declares"), "{}", stderr(&o));
}
