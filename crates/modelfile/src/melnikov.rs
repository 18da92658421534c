//! [`FileMelnikov`]: the Melnikov critical curve of a model file's `[melnikov]` reduction,
//! `q'' + c q' + V'(q) = a F(ω) sin(ωt + φ)`, by the separatrix of `roadchaos-melnikov`'s
//! [`WellOrbit`] (the potential's derivatives derived symbolically).

use roadchaos_expr::{Graph, NodeId, derivative};
use roadchaos_melnikov::{MelnikovError, Potential, Separatrix, WellOrbit};

use crate::error::ModelFileError;
use crate::spec::ModelFile;

/// A model file's potential `V(q)` with its parameters' values, and its derivatives.
/// Variables: `q` (0) and `omega` (1).
#[derive(Debug, Clone)]
pub struct FilePotential {
    graph: Graph,
    value: NodeId,
    slope: NodeId,
    curvature: NodeId,
}

impl Potential for FilePotential {
    fn value(&self, q: f64) -> f64 {
        self.graph.eval(self.value, &[q])
    }
    fn slope(&self, q: f64) -> f64 {
        self.graph.eval(self.slope, &[q])
    }
    fn curvature(&self, q: f64) -> f64 {
        self.graph.eval(self.curvature, &[q])
    }
}

/// The Melnikov criterion of a model file at one set of parameter values: the separatrix of
/// its potential around the rest state's well coordinate, its damping and forcing.
///
/// ```
/// use roadchaos_modelfile::{FileMelnikov, ModelFile};
/// let file = ModelFile::parse(r#"
/// rest = [1, 0]
/// [parameters]
/// delta = 0.1
/// [[state]]
/// name = "x"
/// rate = "v"
/// [[state]]
/// name = "v"
/// rate = "-delta*v + x - x^3 + a*sin(omega*t)"
/// [escape]
/// margin = "-x - 0.5"
/// [well]
/// margin = "max(-x, v^2/2 - x^2/2 + x^4/4)"
/// [melnikov]
/// potential = "-x^2/2 + x^4/4"
/// damping = "delta"
/// "#).unwrap();
/// let m = FileMelnikov::new(&file, &[("delta", 0.2)]).unwrap().unwrap();
/// let pi = std::f64::consts::PI;
/// let closed = 4.0 * 0.2 * (pi / 2.0).cosh() / (3.0 * 2f64.sqrt() * pi);
/// assert!((m.critical_amplitude(1.0).unwrap() - closed).abs() < 1e-9 * closed);
/// ```
#[derive(Debug, Clone)]
pub struct FileMelnikov {
    orbit: WellOrbit<FilePotential>,
    damping: f64,
    forcing: Option<(Graph, NodeId)>,
}

impl FileMelnikov {
    /// The criterion of `file` with `overrides` of its parameters; `None` where the file has
    /// no `[melnikov]` section. Refused (at the potential's line and column) where the
    /// potential has no separatrix around the rest state, or the damping is not finite.
    pub fn new(
        file: &ModelFile,
        overrides: &[(&str, f64)],
    ) -> Result<Option<Self>, ModelFileError> {
        let Some(m) = file.melnikov else {
            return Ok(None);
        };
        let values = file
            .values(overrides)
            .map_err(|e| ModelFileError::at(file.text(), 0, e))?;
        let first_parameter = 3 + file.dimension() as u32;
        let mut vars = |g: &mut Graph, v: u32| match v {
            // the well coordinate, omega; nothing else is read (checked at load)
            3 => g.var(0),
            1 => g.var(1),
            v if v >= first_parameter => g.num(values[(v - first_parameter) as usize]),
            _ => g.num(f64::NAN),
        };
        let mut graph = Graph::new();
        let [value, damping] =
            file.graph
                .copy_into(&[m.potential.node, m.damping.node], &mut graph, &mut vars)[..]
        else {
            unreachable!("two roots, two nodes")
        };
        let slope = derivative(&mut graph, value, 0);
        let curvature = derivative(&mut graph, slope, 0);
        let c = graph.eval(damping, &[]);
        if !c.is_finite() {
            return Err(ModelFileError::at(
                file.text(),
                m.damping.offset,
                format!("the damping is {c}"),
            ));
        }
        let forcing = m.forcing.map(|f| {
            let mut g = Graph::new();
            let node = file.graph.copy_into(&[f.node], &mut g, &mut vars)[0];
            (g, node)
        });
        let potential = FilePotential {
            graph,
            value,
            slope,
            curvature,
        };
        let orbit = WellOrbit::new(potential, file.rest()[0]).map_err(|e| {
            ModelFileError::at(
                file.text(),
                m.potential.offset,
                format!("the Melnikov criterion needs a separatrix: {e}"),
            )
        })?;
        Ok(Some(Self {
            orbit,
            damping: c,
            forcing,
        }))
    }

    /// The separatrix the criterion integrates.
    pub fn separatrix(&self) -> Separatrix {
        self.orbit.separatrix()
    }

    /// The damping coefficient `c`.
    pub fn damping(&self) -> f64 {
        self.damping
    }

    /// The forcing's amplitude per unit `a` at `omega` (1 where the file gives none).
    pub fn forcing(&self, omega: f64) -> f64 {
        self.forcing
            .as_ref()
            .map_or(1.0, |(g, f)| g.eval(*f, &[f64::NAN, omega]))
    }

    /// The smallest amplitude `a` for which the Melnikov function has simple zeros at `omega`
    /// (the homoclinic tangle: fractal basin boundaries and the erosion of the safe basin):
    /// `a_c = c ∫ v² / (|F(ω)| |∫ v e^{iωs} ds|)`.
    pub fn critical_amplitude(&self, omega: f64) -> Result<f64, MelnikovError> {
        let gain = self.forcing(omega).abs();
        if !gain.is_finite() || gain == 0.0 {
            return Err(MelnikovError::NonPositive {
                name: "the forcing's amplitude |F(omega)|",
                value: gain,
            });
        }
        Ok(self.orbit.critical_forcing(self.damping, omega)? / gain)
    }
}
