//! ParaView output: one VTU file per step (vtkio) and a PVD collection indexing them (quick-xml).

use std::fs;
use std::path::{Path, PathBuf};

use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;
use vtkio::model::{
    Attribute, Attributes, ByteOrder, CellType, Cells, DataArray, DataSet, ElementType, IOBuffer, UnstructuredGridPiece, Version,
    VertexNumbers, Vtk,
};

use crate::model::Model;

#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    #[error("I/O error on {path}: {source}")]
    Io { path: PathBuf, source: std::io::Error },
    #[error("could not write {path}: {message}")]
    Format { path: PathBuf, message: String },
}

/// Extra nodal fields (name, components, values of length components·n_nodes).
pub struct NodalField<'a> {
    pub name: &'a str,
    pub components: u32,
    pub values: &'a [f64],
}

/// Writes the current state of `model` as an unstructured grid in the reference configuration
/// with the displacement as a vector field (use ParaView's "Warp By Vector" to deform).
/// Cell fields are Gauss-point averages.
pub fn write_vtu(path: &Path, model: &Model, extra: &[NodalField<'_>]) -> Result<(), OutputError> {
    let mesh = &model.mesh;
    let n_nodes = mesh.nodes.len();
    let points: Vec<f64> = mesh.nodes.iter().flat_map(|p| [p.x, p.y, 0.0]).collect();
    let connectivity: Vec<u64> = mesh.elements.iter().flatten().map(|n| *n as u64).collect();
    let offsets: Vec<u64> = (1..=mesh.elements.len()).map(|e| 4 * e as u64).collect();
    let displacement: Vec<f64> = (0..n_nodes).flat_map(|n| {
        let u = model.displacement(n);
        [u.x, u.y, 0.0]
    }).collect();

    let mean = |f: &dyn Fn(&crate::model::PointResult) -> f64| -> Vec<f64> {
        model.points().iter().map(|pts| pts.iter().map(f).sum::<f64>() / 4.0).collect()
    };
    let stress: Vec<f64> = model
        .points()
        .iter()
        .flat_map(|pts| (0..4).map(move |k| pts.iter().map(|p| p.cauchy[k]).sum::<f64>() / 4.0))
        .collect();
    let array = |name: &str, elem: ElementType, data: Vec<f64>| Attribute::DataArray(DataArray { name: name.into(), elem, data: IOBuffer::F64(data) });

    let mut point = vec![array("displacement", ElementType::Vectors, displacement)];
    for f in extra {
        point.push(array(f.name, ElementType::Generic(f.components), f.values.to_vec()));
    }
    let cell = vec![
        array("equivalent_plastic_strain", ElementType::Scalars { num_comp: 1, lookup_table: None }, mean(&|p| p.eps_p)),
        array("von_mises", ElementType::Scalars { num_comp: 1, lookup_table: None }, mean(&|p| p.von_mises)),
        // The report's "plastic ratio" (its figure 3.4.5): the von Mises stress over the current
        // yield stress sigma_y(eps_p), 1 where the material flows, below 1 where it is elastic.
        array("plastic_ratio", ElementType::Scalars { num_comp: 1, lookup_table: None }, mean(&|p| p.von_mises / model.material.hardening.evaluate(p.eps_p).0)),
        // [xx, yy, zz, xy]
        array("stress", ElementType::Generic(4), stress),
    ];
    let types = vec![CellType::Quad; mesh.elements.len()];
    export_grid(path, "wearsim", points, Cells { cell_verts: VertexNumbers::XML { connectivity, offsets }, types }, Attributes { point, cell })
}

/// Writes one inline unstructured-grid piece as a VTU file.
fn export_grid(path: &Path, title: &str, points: Vec<f64>, cells: Cells, data: Attributes) -> Result<(), OutputError> {
    let vtk = Vtk {
        version: Version::new_xml(1, 0),
        title: title.into(),
        byte_order: ByteOrder::LittleEndian,
        file_path: None,
        data: DataSet::inline(UnstructuredGridPiece { points: IOBuffer::F64(points), cells, data }),
    };
    vtk.export(path).map_err(|e| OutputError::Format { path: path.into(), message: format!("{e:?}") })
}

/// Writes a tool surface (a rigid tool's nodes in their current position) as line cells with
/// nodal fields such as contact pressure and wear, to sit beside the mesh in ParaView.
pub fn write_polyline_vtu(path: &Path, nodes: &[(f64, f64)], extra: &[NodalField<'_>]) -> Result<(), OutputError> {
    let n = nodes.len();
    if n < 2 || extra.iter().any(|f| f.values.len() != f.components as usize * n) {
        return Err(OutputError::Format { path: path.into(), message: "a polyline needs 2 nodes and fields of matching length".into() });
    }
    let points: Vec<f64> = nodes.iter().flat_map(|(x, y)| [*x, *y, 0.0]).collect();
    let connectivity: Vec<u64> = (0..n as u64 - 1).flat_map(|k| [k, k + 1]).collect();
    let offsets: Vec<u64> = (1..n as u64).map(|k| 2 * k).collect();
    let point = extra
        .iter()
        .map(|f| Attribute::DataArray(DataArray { name: f.name.into(), elem: ElementType::Generic(f.components), data: IOBuffer::F64(f.values.to_vec()) }))
        .collect();
    let cells = Cells { cell_verts: VertexNumbers::XML { connectivity, offsets }, types: vec![CellType::Line; n - 1] };
    export_grid(path, "wearsim tool", points, cells, Attributes { point, cell: Vec::new() })
}

/// A ParaView time series: VTU files in a folder plus the PVD file listing them.
pub struct PvdSeries {
    dir: PathBuf,
    stem: String,
    entries: Vec<(f64, String)>,
}

impl PvdSeries {
    pub fn new(dir: &Path, stem: &str) -> Result<Self, OutputError> {
        fs::create_dir_all(dir).map_err(|source| OutputError::Io { path: dir.into(), source })?;
        Ok(PvdSeries { dir: dir.into(), stem: stem.into(), entries: Vec::new() })
    }

    /// Writes the step file and rewrites the PVD so that it is valid after every step.
    pub fn write_step(&mut self, time: f64, model: &Model, extra: &[NodalField<'_>]) -> Result<PathBuf, OutputError> {
        self.push_step(time, |path| write_vtu(path, model, extra))
    }

    /// A step of a tool surface series (see `write_polyline_vtu`).
    pub fn write_polyline_step(&mut self, time: f64, nodes: &[(f64, f64)], extra: &[NodalField<'_>]) -> Result<PathBuf, OutputError> {
        self.push_step(time, |path| write_polyline_vtu(path, nodes, extra))
    }

    fn push_step(&mut self, time: f64, write: impl FnOnce(&Path) -> Result<(), OutputError>) -> Result<PathBuf, OutputError> {
        let name = format!("{}_{:05}.vtu", self.stem, self.entries.len());
        let path = self.dir.join(&name);
        write(&path)?;
        self.entries.push((time, name));
        self.write_pvd()?;
        Ok(path)
    }

    pub fn pvd_path(&self) -> PathBuf {
        self.dir.join(format!("{}.pvd", self.stem))
    }

    fn write_pvd(&self) -> Result<(), OutputError> {
        let path = self.pvd_path();
        let bytes = pvd_xml(&self.entries).map_err(|e| OutputError::Format { path: path.clone(), message: e.to_string() })?;
        fs::write(&path, bytes).map_err(|source| OutputError::Io { path, source })
    }
}

fn pvd_xml(entries: &[(f64, String)]) -> Result<Vec<u8>, quick_xml::Error> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", None, None)))?;
    let mut root = BytesStart::new("VTKFile");
    root.push_attribute(("type", "Collection"));
    root.push_attribute(("version", "0.1"));
    root.push_attribute(("byte_order", "LittleEndian"));
    w.write_event(Event::Start(root))?;
    w.write_event(Event::Start(BytesStart::new("Collection")))?;
    for (t, file) in entries {
        let mut ds = BytesStart::new("DataSet");
        let t = format!("{t:.12e}");
        ds.push_attribute(("timestep", t.as_str()));
        ds.push_attribute(("group", ""));
        ds.push_attribute(("part", "0"));
        ds.push_attribute(("file", file.as_str()));
        w.write_event(Event::Empty(ds))?;
    }
    w.write_event(Event::End(BytesEnd::new("Collection")))?;
    w.write_event(Event::End(BytesEnd::new("VTKFile")))?;
    Ok(w.into_inner())
}
