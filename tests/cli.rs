//! `wearsim run` end to end: files written, CSV values those of the scenario run in-process and
//! of the FMU driven with the same inputs, VTU files that read back, PNG plots of the expected
//! size that are not blank.

use wearsim::cosim::sliding_block_fmu::SlidingBlockFmu;
use wearsim::cosim::Slave;
use wearsim::scenarios::sliding_block::{self, SlidingBlockConfig};

/// Width and height from the IHDR chunk, and whether the image has more than one colour
/// (decoded with the `png` machinery of plotters' image crate would be heavier: a blank white
/// picture compresses to a tiny IDAT, so its size tells).
fn png_info(path: &std::path::Path) -> (u32, u32, usize) {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert_eq!(&bytes[1..4], b"PNG", "{}", path.display());
    let w = u32::from_be_bytes(bytes[16..20].try_into().unwrap());
    let h = u32::from_be_bytes(bytes[20..24].try_into().unwrap());
    (w, h, bytes.len())
}

/// A blank 800 x 600 PNG as plotters writes it, for the not-blank check.
fn blank_png_size() -> usize {
    let path = std::env::temp_dir().join(format!("wearsim-blank-{}.png", std::process::id()));
    {
        use plotters::prelude::*;
        let root = BitMapBackend::new(&path, (800, 600)).into_drawing_area();
        root.fill(&WHITE).unwrap();
        root.present().unwrap();
    }
    let n = std::fs::read(&path).unwrap().len();
    std::fs::remove_file(&path).ok();
    n
}

#[test]
fn wearsim_run_sliding_block_writes_csv_vtu_and_plots_matching_the_library() {
    let out = std::env::temp_dir().join(format!("wearsim-cli-{}", std::process::id()));
    let status = std::process::Command::new(env!("CARGO_BIN_EXE_wearsim"))
        .args(["run", "sliding-block", "--out"])
        .arg(&out)
        .args(["--set", "slide_distance=20", "--set", "slide_steps=4"])
        .status()
        .unwrap();
    assert!(status.success());
    let dir = out.join("sliding-block");
    let csv = std::fs::read_to_string(dir.join("history.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(&header[..3], &["time", "pull_displacement_mm", "pulling_reaction_N_per_mm"]);
    assert!(header.contains(&"wear[11]") && header.contains(&"status[1]"));
    let last: Vec<f64> = lines.last().unwrap().split(',').map(|v| v.parse().unwrap()).collect();

    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/resources/sliding_block.json")).unwrap();
    let mut cfg = SlidingBlockConfig::from_json(&text).unwrap();
    cfg.slide_distance = 20.0;
    cfg.slide_steps = 4;
    let mut sb = sliding_block::build(&cfg).unwrap();
    sb.run(|_, _, _| {}).unwrap();
    let o = sb.outputs();
    assert_eq!(last[1], 20.0);
    assert_eq!(last[2], o.pulling_reaction, "CSV and library disagree");

    // The FMU driven with the same load program in the same increments (0.2 s in phase 1,
    // 0.25 s in phase 2: one internal increment per step) gives the CSV's values. Its drives are
    // interpolated per step, so Newton stops at another iterate within its tolerance: 1e-8 of
    // the force scale (200 N) times the noise factor 4, i.e. 8e-6 N (measured: 5e-8 N).
    let mut fmu = SlidingBlockFmu::new(&text).unwrap();
    let vr = |name: &str| fmu.table().iter().find(|v| v.name == name).unwrap().value_reference;
    let (u, f, max_inc, pull, mu) = (vr("tool_displacement"), vr("blank_holder_force"), vr("max_increment"), vr("pulling_reaction"), vr("mu_avg"));
    fmu.set(max_inc, 0.25).unwrap();
    fmu.initialize(0.0).unwrap();
    let mut t = 0.0;
    for k in 1..=9 {
        let (h, force, disp) = if k <= 5 { (0.2, 200.0 * k as f64 / 5.0, 0.0) } else { (0.25, 200.0, 0.02 * (k - 5) as f64 / 4.0) };
        fmu.set(f, force).unwrap();
        fmu.set(u, disp).unwrap();
        fmu.do_step(t, h).unwrap();
        t += h;
    }
    let close = |a: f64, b: f64| (a - b).abs() <= 4.0 * 1e-8 * 200.0;
    assert!(close(fmu.get(pull), last[2]), "FMU {} vs CSV {}", fmu.get(pull), last[2]);
    let mu_col = header.iter().position(|h| *h == "mu_avg").unwrap();
    assert!(close(200.0 * fmu.get(mu), 200.0 * last[mu_col]), "FMU {} vs CSV {}", fmu.get(mu), last[mu_col]);

    let blank = blank_png_size();
    for png in ["pulling_reaction.png", "mu_avg.png", "deformed_mesh.png"] {
        let (w, h, size) = png_info(&dir.join(png));
        assert_eq!((w, h), (800, 600), "{png}");
        assert!(size > 2 * blank, "{png} looks blank ({size} bytes, a blank one has {blank})");
    }
    let vtus = std::fs::read_dir(&dir).unwrap().filter(|e| e.as_ref().unwrap().path().extension().is_some_and(|x| x == "vtu")).count();
    assert!(vtus >= 5, "{vtus} VTU files");
    vtkio::Vtk::import(dir.join("sliding_block_00000.vtu")).expect("VTU reads back");
    std::fs::remove_dir_all(&out).ok();
}


#[test]
fn wearsim_run_bending_under_tension_writes_history_wear_profiles_vtu_and_plots() {
    let out = std::env::temp_dir().join(format!("wearsim-cli-but-{}", std::process::id()));
    let status = std::process::Command::new(env!("CARGO_BIN_EXE_wearsim"))
        .args(["run", "bending-under-tension", "--out"])
        .arg(&out)
        .args(["--set", "pull_distance=1", "--set", "pull_steps=10"])
        .status()
        .unwrap();
    assert!(status.success());
    let dir = out.join("bending-under-tension");
    let csv = std::fs::read_to_string(dir.join("history.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    assert_eq!(&header[..4], &["time", "pull_mm", "pulling_reaction_N_per_mm", "back_tension_N_per_mm"]);
    let last: Vec<f64> = csv.lines().last().unwrap().split(',').map(|v| v.parse().unwrap()).collect();
    assert_eq!(last[1], 1.0);
    // Steady by 1 mm of pull: F2 above the capstan value 265.9 N/mm (docs/verification.md).
    assert!(last[2] > 265.9, "F2 = {}", last[2]);
    let wear = std::fs::read_to_string(dir.join("wear_profiles.csv")).unwrap();
    assert!(wear.lines().count() > 100);
    let blank = blank_png_size();
    for png in ["pulling_reaction.png", "mu_avg.png", "die_wear.png", "blank_holder_wear.png", "deformed_mesh.png"] {
        let (w, h, size) = png_info(&dir.join(png));
        assert_eq!((w, h), (800, 600), "{png}");
        assert!(size > 2 * blank, "{png} looks blank");
    }
    vtkio::Vtk::import(dir.join("bending_under_tension_00001.vtu")).expect("VTU reads back");
    // The die surface series, with its wear field.
    let die = vtkio::Vtk::import(dir.join("die_00001.vtu")).expect("die VTU reads back");
    let vtkio::model::DataSet::UnstructuredGrid { pieces, .. } = die.data else { panic!("not a grid") };
    let vtkio::model::Piece::Inline(piece) = &pieces[0] else { panic!("not inline") };
    assert!(piece.data.point.iter().any(|a| matches!(a, vtkio::model::Attribute::DataArray(d) if d.name == "wear")));
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn wearsim_run_cutting_writes_history_wear_maps_plots_and_a_vtu_with_the_plastic_ratio() {
    let out = std::env::temp_dir().join(format!("wearsim-cli-cutting-{}", std::process::id()));
    let status = std::process::Command::new(env!("CARGO_BIN_EXE_wearsim"))
        .args(["run", "cutting", "--out"])
        .arg(&out)
        .args(["--set", "punch_travel=0.01", "--set", "steps=10"])
        .status()
        .unwrap();
    assert!(status.success());
    let dir = out.join("cutting");
    let csv = std::fs::read_to_string(dir.join("history.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    assert_eq!(&header[..3], &["time", "punch_travel_mm", "punch_force_N_per_mm"]);
    let last: Vec<f64> = csv.lines().last().unwrap().split(',').map(|v| v.parse().unwrap()).collect();
    assert!((last[1] - 0.01).abs() < 1e-12 && last[2] > 0.0, "{last:?}");
    let wear = std::fs::read_to_string(dir.join("wear_maps.csv")).unwrap();
    let config: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/resources/cutting.json")).unwrap()).unwrap();
    let segments: u64 = ["tool_face_segments", "tool_flank_segments", "edge_segments"].iter().map(|k| config[k].as_u64().unwrap()).sum();
    assert_eq!(wear.lines().count() as u64, 1 + 2 * (segments + 1), "every node of both tools (a rounded edge)");
    let blank = blank_png_size();
    for png in ["punch_force.png", "wear.png", "deformed_mesh.png"] {
        let (_, _, size) = png_info(&dir.join(png));
        assert!(size > 2 * blank, "{png} looks blank");
    }
    // The report's plastic ratio (figure 3.4.5): von Mises over sigma_y(eps_p). The return
    // mapping puts the Kirchhoff stress on the yield surface at a flowing point, and the Cauchy
    // stress is it over J (within 1 % of 1 here), so no cell exceeds 1 by more than that and the
    // cells of the shear zone, all four points flowing, reach it.
    let vtu = vtkio::Vtk::import(dir.join("cutting_00000.vtu")).expect("VTU reads back");
    let vtkio::model::DataSet::UnstructuredGrid { pieces, .. } = vtu.data else { panic!("not a grid") };
    let vtkio::model::Piece::Inline(piece) = &pieces[0] else { panic!("not inline") };
    let ratio: Vec<f64> = piece.data.cell.iter().find_map(|a| match a {
        vtkio::model::Attribute::DataArray(d) if d.name == "plastic_ratio" => d.data.clone().cast_into::<f64>(),
        _ => None,
    }).expect("a plastic_ratio cell field");
    let largest = ratio.iter().cloned().fold(0.0, f64::max);
    assert!(largest > 0.99 && largest < 1.01, "largest plastic ratio {largest}");
    assert!(ratio.iter().all(|r| *r >= 0.0));
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn wearsim_version_prints_the_crate_version() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_wearsim")).arg("--version").output().unwrap();
    assert!(out.status.success());
    assert_eq!(String::from_utf8(out.stdout).unwrap().trim(), concat!("wearsim ", env!("CARGO_PKG_VERSION")));
}
