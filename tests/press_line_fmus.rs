//! The press line's FMUs (CrankPress, ToolLife) with the built BendingUnderTension.fmu, loaded with
//! the `fmi` crate as importer (run ./build_fmu.sh first; the test command does): a fixed-step
//! Jacobi master in Rust like fmpy's and libcosim's, FMU states of the whole system restored and
//! continued bit for bit, and the press's refusals of bad input.

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::FmiStatus;

use crate::common;
use common::{import, import_vr as vr, start};

/// The press line's step (examples/press_line/press_line.py): 128 per revolution.
const H: f64 = 1.0 / 128.0;

struct Line {
    press: InstanceCS,
    forming: InstanceCS,
    life: InstanceCS,
    /// Value references: press (process_force in; tool_displacement, blank_holder_force, stroke
    /// out), forming (tool_displacement, blank_holder_force, stroke in; pulling_reaction,
    /// max_wear_depth, strokes_done out), tool life (wear_depth, strokes_done in;
    /// predicted_tool_life out).
    p: [u32; 4],
    f: [u32; 6],
    l: [u32; 3],
    /// Connected outputs of the last communication point: u, F_BH, F2, wear [Real]; stroke,
    /// strokes done [Integer].
    real: [f64; 4],
    int: [i32; 2],
}

impl Line {
    fn new(press: &Fmi2Import, forming: &Fmi2Import, life: &Fmi2Import, tag: &str) -> Line {
        Line {
            p: ["process_force", "tool_displacement", "blank_holder_force", "stroke"].map(|n| vr(press, n)),
            f: ["tool_displacement", "blank_holder_force", "stroke", "pulling_reaction", "max_wear_depth", "strokes_done"].map(|n| vr(forming, n)),
            l: ["wear_depth", "strokes_done", "predicted_tool_life"].map(|n| vr(life, n)),
            press: start(press, &format!("press-{tag}")),
            forming: start(forming, &format!("forming-{tag}")),
            life: start(life, &format!("life-{tag}")),
            real: [0.0; 4],
            int: [0; 2],
        }
    }

    /// One Jacobi step: inputs from the last point's outputs, every FMU steps, outputs read.
    /// Returns (F2, largest wear, predicted tool life).
    fn step(&mut self, k: usize) -> [f64; 3] {
        let t = k as f64 * H;
        let [u, bhf, f2, wear] = self.real;
        let [stroke, done] = self.int;
        Common::set_real(&mut self.press, &[self.p[0]], &[f2]).unwrap();
        Common::set_real(&mut self.forming, &self.f[..2], &[u, bhf]).unwrap();
        Common::set_integer(&mut self.forming, &[self.f[2]], &[stroke]).unwrap();
        Common::set_real(&mut self.life, &[self.l[0]], &[wear]).unwrap();
        Common::set_integer(&mut self.life, &[self.l[1]], &[done]).unwrap();
        for inst in [&mut self.press, &mut self.forming, &mut self.life] {
            inst.do_step(t, H, true).expect("doStep");
        }
        let mut r = [0.0; 2];
        Common::get_real(&mut self.press, &self.p[1..3], &mut r).unwrap();
        let mut s = [0; 1];
        Common::get_integer(&mut self.press, &[self.p[3]], &mut s).unwrap();
        let mut fr = [0.0; 2];
        Common::get_real(&mut self.forming, &self.f[3..5], &mut fr).unwrap();
        let mut fd = [0; 1];
        Common::get_integer(&mut self.forming, &[self.f[5]], &mut fd).unwrap();
        let mut life = [0.0; 1];
        Common::get_real(&mut self.life, &[self.l[2]], &mut life).unwrap();
        self.real = [r[0], r[1], fr[0], fr[1]];
        self.int = [s[0], fd[0]];
        [fr[0], fr[1], life[0]]
    }
}

#[test]
fn press_line_in_a_rust_master_restores_the_whole_system_from_fmu_states_bit_for_bit() {
    let (press, forming, life) = (import("CrankPress"), import("BendingUnderTension"), import("ToolLife"));
    let mut line = Line::new(&press, &forming, &life, "a");
    // Up to the draw of the first stroke (contact at about 0.43 of a revolution).
    for k in 0..52 {
        line.step(k);
    }
    let saved = [line.press.get_fmu_state().unwrap(), line.forming.get_fmu_state().unwrap(), line.life.get_fmu_state().unwrap()];
    let (real, int) = (line.real, line.int);
    // Through the draw, bottom dead centre and into the second stroke.
    let first: Vec<[f64; 3]> = (52..136).map(|k| line.step(k)).collect();
    assert!(first.iter().any(|o| o[0] > 250.0), "the tool pulls the strip");
    assert_eq!(line.int[1], 1, "one stroke done");
    assert!(first.last().unwrap()[2] > 100.0, "a tool life is predicted once a stroke is done");
    line.press.set_fmu_state(&saved[0]).ok().unwrap();
    line.forming.set_fmu_state(&saved[1]).ok().unwrap();
    line.life.set_fmu_state(&saved[2]).ok().unwrap();
    (line.real, line.int) = (real, int);
    let again: Vec<[f64; 3]> = (52..136).map(|k| line.step(k)).collect();
    let bits = |v: &[[f64; 3]]| v.iter().flatten().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&first), bits(&again));
}

#[test]
fn crank_press_refuses_bad_input_and_nonsense_parameters_and_keeps_its_state() {
    let press = import("CrankPress");
    let (force, stiffness, u) = (vr(&press, "process_force"), vr(&press, "frame_stiffness"), vr(&press, "tool_displacement"));
    let mut inst = start(&press, "refusals");
    assert!(Common::set_real(&mut inst, &[force], &[f64::NAN]).is_err(), "NaN input");
    assert!(Common::set_real(&mut inst, &[stiffness], &[2e7]).is_err(), "a fixed parameter after initialization");
    for k in 0..64 {
        inst.do_step(k as f64 * H, H, true).expect("doStep");
    }
    let mut before = [0.0];
    Common::get_real(&mut inst, &[u], &mut before).unwrap();
    assert!(inst.do_step(0.3, H, true).is_err(), "a step from the wrong time");
    assert!(inst.do_step(0.5, -H, true).is_err(), "a negative step");
    let mut after = [0.0];
    Common::get_real(&mut inst, &[u], &mut after).unwrap();
    assert_eq!(before[0].to_bits(), after[0].to_bits());
    inst.do_step(0.5, H, true).expect("the instance goes on");

    // A connecting rod shorter than the crank cannot turn: initialization fails.
    let mut bad = press.instantiate_cs("bad", false, true).unwrap();
    Common::setup_experiment(&mut bad, None, 0.0, None).unwrap();
    Common::set_real(&mut bad, &[vr(&press, "rod_length")], &[0.01]).unwrap();
    Common::enter_initialization_mode(&mut bad).unwrap();
    assert!(Common::exit_initialization_mode(&mut bad).is_err());
}
