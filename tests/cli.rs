//! `wearsim run sliding-block` end to end: files written, CSV values those of the scenario run
//! in-process with the same overrides, PNG plots of the expected size.

use wearsim::scenarios::sliding_block::{self, SlidingBlockConfig};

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

    for png in ["pulling_reaction.png", "mu_avg.png"] {
        let bytes = std::fs::read(dir.join(png)).unwrap();
        assert_eq!(&bytes[1..4], b"PNG");
        // IHDR width and height (big endian) at offsets 16 and 20.
        let w = u32::from_be_bytes(bytes[16..20].try_into().unwrap());
        let h = u32::from_be_bytes(bytes[20..24].try_into().unwrap());
        assert_eq!((w, h), (800, 600));
    }
    let vtus = std::fs::read_dir(&dir).unwrap().filter(|e| e.as_ref().unwrap().path().extension().is_some_and(|x| x == "vtu")).count();
    assert!(vtus >= 5, "{vtus} VTU files");
    vtkio::Vtk::import(dir.join("sliding_block_00000.vtu")).expect("VTU reads back");
    std::fs::remove_dir_all(&out).ok();
}
