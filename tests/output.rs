//! Result files can be read back: VTU through vtkio's reader, the PVD as XML, CSV as numbers.

use vtkio::model::{Attribute, DataSet, IOBuffer};
use wearsim::output::{CsvHistory, PvdSeries};
use wearsim::scenarios::strip_bending::{self, StripBending};
use wearsim::solver::{NewtonSettings, NewtonSolver, StepControl, Stepper};

#[test]
fn vtu_series_and_csv_read_back_with_the_model_values() {
    let dir = std::env::temp_dir().join(format!("wearsim-output-{}", std::process::id()));
    let params = StripBending { elements_along: 10, elements_through: 2, tip_displacement: 5.0, ..Default::default() };
    let (mut model, right) = strip_bending::build(&params).unwrap();
    let mut solver = NewtonSolver::new(NewtonSettings::default());
    Stepper::new(StepControl { initial_increment: 0.5, max_increment: 0.5, ..Default::default() }).advance(&mut model, &mut solver, 1.0, |_, _| {}).unwrap();
    let mut pvd = PvdSeries::new(&dir, "strip").unwrap();
    let vtu = pvd.write_step(1.0, &model, &[]).unwrap();
    let mut csv = CsvHistory::create(&dir.join("h.csv"), &["time", "reaction"]).unwrap();
    csv.push(&[1.0, model.reaction(&right, 1)]).unwrap();

    let back = vtkio::Vtk::import(&vtu).expect("VTU parses");
    let DataSet::UnstructuredGrid { pieces, .. } = back.data else { panic!("not an unstructured grid") };
    let piece = pieces[0].load_piece_data(None).unwrap();
    assert_eq!(piece.num_points(), model.mesh.nodes.len());
    let disp = piece.data.point.iter().find_map(|a| match a {
        Attribute::DataArray(d) if d.name == "displacement" => Some(d.data.clone()),
        _ => None,
    });
    let Some(IOBuffer::F64(d)) = disp else { panic!("displacement array missing") };
    let tip = right[right.len() - 1];
    assert_eq!(d[3 * tip + 1], model.displacement(tip).y);
    assert!((d[3 * tip + 1] + 5.0).abs() < 1e-9);

    let pvd_text = std::fs::read_to_string(pvd.pvd_path()).unwrap();
    assert!(pvd_text.contains("file=\"strip_00000.vtu\"") && pvd_text.contains("type=\"Collection\""));
    let csv_text = std::fs::read_to_string(dir.join("h.csv")).unwrap();
    let row: Vec<f64> = csv_text.lines().nth(1).unwrap().split(',').map(|v| v.parse().unwrap()).collect();
    assert_eq!(row[1], model.reaction(&right, 1));
    std::fs::remove_dir_all(&dir).ok();
}
