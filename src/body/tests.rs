//! Loader error paths: every malformed file is rejected with an error naming its key.

use glam::DVec3;

use super::*;
use crate::npy::NpzOut;

struct TempDir(PathBuf);

impl TempDir {
    fn new(tag: &str) -> Self {
        let dir = std::env::temp_dir().join(format!("hmdposer-body-{tag}-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        Self(dir)
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        std::fs::remove_dir_all(&self.0).ok();
    }
}

/// A tiny SMPL-H-like file: 4 vertices per joint, each joint regressed from its own four.
struct SmplhArrays {
    v_template: Vec<f64>,
    shapedirs: Vec<f32>,
    num_dirs: usize,
    regressor: Vec<f64>,
    kintree: Vec<i64>,
    num_joints: usize,
}

impl SmplhArrays {
    fn new(num_joints: usize, num_dirs: usize) -> Self {
        let num_vertices = num_joints * 4;
        let v_template = (0..num_vertices * 3)
            .map(|i| (i as f64 * 0.37).sin())
            .collect();
        let shapedirs = (0..num_vertices * 3 * num_dirs)
            .map(|i| (i as f32 * 0.11).cos() * 0.01)
            .collect();
        let mut regressor = vec![0.0; num_joints * num_vertices];
        for j in 0..num_joints {
            regressor[j * num_vertices + j * 4..j * num_vertices + j * 4 + 4].fill(0.25);
        }
        let mut parents: Vec<i64> = SMPL_PARENTS.to_vec();
        parents.resize(num_joints, 20);
        parents[0] = 4294967295;
        let kintree = parents.into_iter().chain(0..num_joints as i64).collect();
        Self {
            v_template,
            shapedirs,
            num_dirs,
            regressor,
            kintree,
            num_joints,
        }
    }

    fn write(&self, path: &Path, skip: &str) {
        let nv = self.v_template.len() / 3;
        let mut out = NpzOut::create(path).unwrap();
        if skip != "v_template" {
            out.add("v_template", &[nv, 3], &self.v_template).unwrap();
        }
        if skip != "shapedirs" {
            let rows = self.shapedirs.len() / (3 * self.num_dirs);
            out.add("shapedirs", &[rows, 3, self.num_dirs], &self.shapedirs)
                .unwrap();
        }
        if skip != "J_regressor" {
            let columns = self.regressor.len() / self.num_joints;
            out.add("J_regressor", &[self.num_joints, columns], &self.regressor)
                .unwrap();
        }
        if skip != "kintree_table" {
            out.add("kintree_table", &[2, self.num_joints], &self.kintree)
                .unwrap();
        }
        out.finish().unwrap();
    }
}

fn problem_of(result: Result<BodyModel, BodyModelError>) -> BodyModelError {
    match result.expect_err("malformed file was accepted") {
        BodyModelError::InFile { problem, .. } => *problem,
        other => other,
    }
}

#[test]
fn smplh_joints_are_the_regressed_template() {
    let dir = TempDir::new("smplh");
    let arrays = SmplhArrays::new(24, 10);
    arrays.write(&dir.0.join("m.npz"), "");
    let body = BodyModel::load(dir.0.join("m.npz")).unwrap();
    for j in 0..NUM_JOINTS {
        let mean: DVec3 = (0..4)
            .map(|i| DVec3::from_slice(&arrays.v_template[(j * 4 + i) * 3..]))
            .sum::<DVec3>()
            / 4.0;
        assert!((body.joints_template()[j] - mean).length() < 1e-12);
    }
    // Only 10 directions in the file: betas 10..15 are zero-padded and move nothing.
    let v = j_vertex_dir(&arrays, 5, 3, 2);
    assert!((body.joint_shapedirs()[5][3].z - v).abs() < 1e-7);
    assert_eq!(body.joint_shapedirs()[5][12], DVec3::ZERO);
}

/// Joint j's regressed shape direction k, axis c, computed directly from the arrays.
fn j_vertex_dir(arrays: &SmplhArrays, j: usize, k: usize, c: usize) -> f64 {
    let n = arrays.num_dirs;
    (0..4)
        .map(|i| arrays.shapedirs[(j * 4 + i) * 3 * n + c * n + k] as f64 * 0.25)
        .sum()
}

#[test]
fn smplh_shape_errors_name_the_key() {
    let dir = TempDir::new("shape");
    let path = dir.0.join("m.npz");
    let mut arrays = SmplhArrays::new(52, 16);
    arrays.v_template.truncate(arrays.v_template.len() - 3); // one vertex short
    arrays.write(&path, "");
    let err = problem_of(BodyModel::from_smplh_npz(&path));
    assert!(
        matches!(
            err,
            BodyModelError::Shape {
                key: "shapedirs",
                ..
            }
        ),
        "{err}"
    );

    let arrays = SmplhArrays::new(20, 16);
    arrays.write(&path, "");
    let err = problem_of(BodyModel::from_smplh_npz(&path));
    assert!(
        matches!(
            err,
            BodyModelError::Shape {
                key: "J_regressor",
                ..
            }
        ),
        "{err}"
    );
}

#[test]
fn missing_keys_are_reported() {
    let dir = TempDir::new("missing");
    let path = dir.0.join("m.npz");
    SmplhArrays::new(52, 16).write(&path, "kintree_table");
    let err = BodyModel::load(&path).unwrap_err();
    assert!(
        matches!(&err, BodyModelError::Npy(NpyError::Missing { name, .. }) if name == "kintree_table"),
        "{err}"
    );

    let mut out = NpzOut::create(&path).unwrap();
    out.add("something", &[1], &[1.0f64]).unwrap();
    out.finish().unwrap();
    let err = problem_of(BodyModel::load(&path));
    assert!(
        matches!(&err, BodyModelError::UnrecognisedKeys { found } if found == "something"),
        "{err}"
    );
}

#[test]
fn wrong_trees_are_rejected() {
    let dir = TempDir::new("tree");
    let path = dir.0.join("m.npz");
    let mut arrays = SmplhArrays::new(52, 16);
    arrays.kintree[16] = 12; // l_shoulder hung from the neck instead of l_collar
    arrays.write(&path, "");
    let err = problem_of(BodyModel::load(&path));
    assert!(
        matches!(
            err,
            BodyModelError::Tree {
                joint: 16,
                found: 12,
                expected: 13,
                ..
            }
        ),
        "{err}"
    );

    arrays.kintree[16] = 18; // a child listed before its parent
    arrays.write(&path, "");
    let err = problem_of(BodyModel::load(&path));
    assert!(
        matches!(
            err,
            BodyModelError::ParentOrder {
                joint: 16,
                parent: 18,
                ..
            }
        ),
        "{err}"
    );

    let mut arrays = SmplhArrays::new(52, 16);
    arrays.kintree[0] = 3; // the root must not have a parent joint
    arrays.write(&path, "");
    let err = problem_of(BodyModel::load(&path));
    assert!(
        matches!(err, BodyModelError::Tree { joint: 0, .. }),
        "{err}"
    );
}

#[test]
fn non_finite_values_are_rejected() {
    let dir = TempDir::new("nan");
    let path = dir.0.join("m.npz");
    let mut arrays = SmplhArrays::new(52, 16);
    arrays.shapedirs[100] = f32::NAN;
    arrays.write(&path, "");
    let err = problem_of(BodyModel::load(&path));
    assert!(
        matches!(
            err,
            BodyModelError::NonFinite {
                key: "shapedirs",
                index: 100
            }
        ),
        "{err}"
    );

    let mut dirs = [[DVec3::ZERO; NUM_BETAS]; NUM_JOINTS];
    dirs[2][1].y = f64::INFINITY;
    let err = BodyModel::new([DVec3::ZERO; NUM_JOINTS], dirs, None).unwrap_err();
    assert!(
        matches!(
            err,
            BodyModelError::NonFinite {
                key: "joint_shapedirs",
                index: 100
            }
        ),
        "{err}"
    );
}

#[test]
fn open_body_round_trips_with_provenance() {
    let dir = TempDir::new("open");
    let path = dir.0.join("body.npz");
    let smplh = dir.0.join("m.npz");
    SmplhArrays::new(52, 16).write(&smplh, "");
    let body = BodyModel::load(&smplh).unwrap();
    let body = BodyModel::new(
        *body.joints_template(),
        *body.joint_shapedirs(),
        Some("synthetic test body".into()),
    )
    .unwrap();
    body.write_open_body_npz(&path).unwrap();
    let back = BodyModel::load(&path).unwrap();
    assert_eq!(back, body);
    assert_eq!(back.provenance(), Some("synthetic test body"));
}

/// Adds one array to an archive being written.
type AddArray<'a> = &'a dyn Fn(&mut NpzOut);

/// Writes an open body file with one array replaced.
fn write_open_body(path: &Path, replace: &str, bad: AddArray) {
    let template = vec![0.0f64; NUM_JOINTS * 3];
    let dirs = vec![0.0f64; NUM_JOINTS * 3 * NUM_BETAS];
    let mut out = NpzOut::create(path).unwrap();
    let keys: [(&str, AddArray); 4] = [
        ("format", &|o| {
            o.add(
                "format",
                &[OPEN_BODY_FORMAT.len()],
                OPEN_BODY_FORMAT.as_bytes(),
            )
            .unwrap()
        }),
        ("parents", &|o| {
            o.add("parents", &[NUM_JOINTS], &SMPL_PARENTS).unwrap()
        }),
        ("joints_template", &|o| {
            o.add("joints_template", &[NUM_JOINTS, 3], &template)
                .unwrap()
        }),
        ("joint_shapedirs", &|o| {
            o.add("joint_shapedirs", &[NUM_JOINTS, 3, NUM_BETAS], &dirs)
                .unwrap()
        }),
    ];
    for (key, add) in keys {
        if key == replace {
            bad(&mut out);
        } else {
            add(&mut out);
        }
    }
    out.finish().unwrap();
}

#[test]
fn open_body_errors_name_the_key() {
    let dir = TempDir::new("open-bad");
    let path = dir.0.join("body.npz");

    write_open_body(&path, "format", &|o| {
        o.add("format", &[15], b"hmdposer-body/9").unwrap()
    });
    let err = problem_of(BodyModel::load(&path));
    assert!(
        matches!(&err, BodyModelError::Format { found } if found == "hmdposer-body/9"),
        "{err}"
    );

    write_open_body(&path, "format", &|o| {
        o.add("format", &[2], &[0xffu8, 0xfe]).unwrap()
    });
    let err = problem_of(BodyModel::load(&path));
    assert!(
        matches!(err, BodyModelError::NotUtf8 { key: "format" }),
        "{err}"
    );

    write_open_body(&path, "joints_template", &|o| {
        o.add("joints_template", &[21, 3], &[0.0f64; 63]).unwrap()
    });
    let err = problem_of(BodyModel::load(&path));
    assert!(
        matches!(
            err,
            BodyModelError::Shape {
                key: "joints_template",
                ..
            }
        ),
        "{err}"
    );
    assert!(
        err.to_string().contains("[21, 3]") && err.to_string().contains("[22, 3]"),
        "{err}"
    );

    let mut parents = SMPL_PARENTS;
    parents[20] = 17;
    write_open_body(&path, "parents", &|o| {
        o.add("parents", &[NUM_JOINTS], &parents).unwrap()
    });
    let err = problem_of(BodyModel::load(&path));
    assert!(
        matches!(
            err,
            BodyModelError::Tree {
                key: "parents",
                joint: 20,
                name: "l_wrist",
                ..
            }
        ),
        "{err}"
    );

    let mut dirs = vec![0.0f64; NUM_JOINTS * 3 * NUM_BETAS];
    dirs[7] = f64::NAN;
    write_open_body(&path, "joint_shapedirs", &|o| {
        o.add("joint_shapedirs", &[NUM_JOINTS, 3, NUM_BETAS], &dirs)
            .unwrap()
    });
    let err = BodyModel::load(&path).unwrap_err();
    assert!(
        err.to_string().starts_with(&path.display().to_string()),
        "{err}"
    );
    assert!(
        matches!(
            err.problem(),
            BodyModelError::NonFinite {
                key: "joint_shapedirs",
                index: 7
            }
        ),
        "{err}"
    );
}

#[test]
fn rest_joints_are_linear_in_shape() {
    let mut template = [DVec3::ZERO; NUM_JOINTS];
    template[4] = DVec3::new(0.1, -0.4, 0.0);
    let mut dirs = [[DVec3::ZERO; NUM_BETAS]; NUM_JOINTS];
    dirs[4][0] = DVec3::new(0.0, -0.01, 0.0);
    dirs[4][15] = DVec3::new(0.02, 0.0, 0.0);
    let body = BodyModel::new(template, dirs, None).unwrap();
    let mut betas = [0.0f32; NUM_BETAS];
    betas[0] = 2.0;
    betas[15] = -1.0;
    let expected = DVec3::new(0.08, -0.42, 0.0);
    assert!((body.rest_joints(&betas)[4] - expected).length() < 1e-12);
    let betas64 = betas.map(f64::from);
    assert_eq!(body.rest_joints(&betas64), body.rest_joints(&betas));
}

#[test]
fn bytes_load_like_the_file_for_both_formats() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for file in [
        "tests/fixtures/kinematics/smplh_model.npz",
        "models/default/body.npz",
    ] {
        let path = root.join(file);
        let bytes = std::fs::read(&path).unwrap();
        let from_bytes = BodyModel::from_npz_bytes(&bytes, "<test bytes>").unwrap();
        assert_eq!(from_bytes, BodyModel::load(&path).unwrap(), "{file}");
    }
}

#[test]
fn corrupted_bytes_are_refused_naming_the_label() {
    let bytes =
        std::fs::read(Path::new(env!("CARGO_MANIFEST_DIR")).join("models/default/body.npz"))
            .unwrap();
    let err = BodyModel::from_npz_bytes(&bytes[..bytes.len() / 3], "<cut body>").unwrap_err();
    assert!(err.to_string().starts_with("<cut body>: "), "{err}");
}
