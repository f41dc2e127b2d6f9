//! Blendermann's (1994) wind loads per ship type (MSS `blendermann94`; Fossen 2021, §10.1.2).
//!
//! W. Blendermann, "Parameter identification of wind loads on ships", *Journal of Wind
//! Engineering and Industrial Aerodynamics* 51 (1994) 339–351, fitted one formula with four
//! parameters per ship type — the transverse drag coefficient `CD_t`, the longitudinal drag
//! coefficients `CD_l,AF(0)` (head wind) and `CD_l,AF(π)` (following wind) on the frontal area,
//! the cross-force parameter `δ` and the rolling-moment factor `κ` — to wind-tunnel data:
//!
//! ```text
//! CD_l = CD_l,AF(γ) A_F / A_L,         CD_l,AF(γ) = CD_l,AF(0) for |γ| ≤ π/2, CD_l,AF(π) otherwise
//! d(γ) = 1 − (δ/2) (1 − CD_l/CD_t) sin²(2γ)
//! C_X = −CD_l,AF(γ) cos γ / d,         C_Y = CD_t sin γ / d
//! C_K = κ (s_H / H_M) C_Y,             C_N = [s_L/L_oa − 0.18 (|γ| − π/2)] C_Y
//! ```
//!
//! with `H_M = A_L/L_oa` the mean height of the lateral area, `s_H` the **height** of the centroid
//! of `A_L` above the waterline and `s_L` its **longitudinal** position from the main section
//! (positive forward). The loads are `τ = ½ ρ_a V_rw² [C_X A_F, C_Y A_L, 0, C_K A_L H_M, 0,
//! C_N A_L L_oa]`; the roll moment is thus `K = κ s_H Y`.
//!
//! **Where this differs from MSS.** MSS's help text describes `sH` as the horizontal and `sL` as
//! the vertical distance of the centroid, while its formulas (and Blendermann's) use them the
//! other way round, as here. MSS writes `C_N = [s_L/L − 0.18 (γ − π/2)] C_Y`, which for `γ < 0`
//! is not the mirror image of `γ > 0` (at `γ = −π/2` it puts the centre of effort `0.18π L`
//! ahead of `s_L`); here `|γ|` is used, so `C_N(−γ) = −C_N(γ)`. For `0 ≤ γ ≤ π` both agree. MSS
//! returns no roll moment in `tau_w`; [`wind_load`](super::wind_load) includes it.

use super::coefficients::{WindAreas, WindCoefficientModel, WindCoefficients, finite_angle};
use super::relative::wrap_angle;
use crate::error::{Error, Result, positive};
use crate::real::{Real, cst};

/// Blendermann's four parameters of one ship type (the five numbers of his table).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BlendermannParameters {
    /// Transverse drag coefficient `CD_t` (—).
    pub cd_t: f64,
    /// Longitudinal drag coefficient on the frontal area in a head wind, `CD_l,AF(0)` (—).
    pub cd_l_af_bow: f64,
    /// Longitudinal drag coefficient on the frontal area in a following wind, `CD_l,AF(π)` (—).
    pub cd_l_af_stern: f64,
    /// Cross-force parameter `δ` (—).
    pub delta: f64,
    /// Rolling-moment factor `κ` (—).
    pub kappa: f64,
}

/// The 17 ship types of Blendermann (1994), numbered as MSS `blendermann94`'s `vessel_no`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum ShipType {
    /// 1. Car carrier.
    CarCarrier,
    /// 2. Cargo vessel, loaded.
    CargoLoaded,
    /// 3. Cargo vessel, container on deck.
    CargoContainerOnDeck,
    /// 4. Container ship, loaded.
    ContainerShipLoaded,
    /// 5. Destroyer.
    Destroyer,
    /// 6. Diving support vessel.
    DivingSupport,
    /// 7. Drilling vessel.
    DrillingVessel,
    /// 8. Ferry.
    Ferry,
    /// 9. Fishing vessel.
    FishingVessel,
    /// 10. Liquefied natural gas tanker.
    LngTanker,
    /// 11. Offshore supply vessel.
    OffshoreSupply,
    /// 12. Passenger liner.
    PassengerLiner,
    /// 13. Research vessel.
    ResearchVessel,
    /// 14. Speed boat.
    SpeedBoat,
    /// 15. Tanker, loaded.
    TankerLoaded,
    /// 16. Tanker, in ballast.
    TankerBallast,
    /// 17. Tender.
    Tender,
}

impl ShipType {
    /// All 17 types, in MSS's order (`ALL[n − 1]` is `vessel_no = n`).
    pub const ALL: [ShipType; 17] = [
        ShipType::CarCarrier,
        ShipType::CargoLoaded,
        ShipType::CargoContainerOnDeck,
        ShipType::ContainerShipLoaded,
        ShipType::Destroyer,
        ShipType::DivingSupport,
        ShipType::DrillingVessel,
        ShipType::Ferry,
        ShipType::FishingVessel,
        ShipType::LngTanker,
        ShipType::OffshoreSupply,
        ShipType::PassengerLiner,
        ShipType::ResearchVessel,
        ShipType::SpeedBoat,
        ShipType::TankerLoaded,
        ShipType::TankerBallast,
        ShipType::Tender,
    ];

    /// The type of MSS's `vessel_no` (1–17).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] outside 1–17.
    pub fn from_mss(vessel_no: i64) -> Result<Self> {
        if (1..=17).contains(&vessel_no) {
            Ok(Self::ALL[(vessel_no - 1) as usize])
        } else {
            Err(Error::OutOfRange {
                name: "vessel_no",
                value: vessel_no as f64,
                expected: "an integer in 1..=17",
            })
        }
    }

    /// MSS's `vessel_no` (1–17).
    pub fn mss_number(self) -> u8 {
        Self::ALL
            .iter()
            .position(|t| *t == self)
            .map_or(0, |i| i as u8 + 1)
    }

    /// A short snake_case name (`"car_carrier"`, …, `"tender"`), as used by the Python layer.
    pub fn name(self) -> &'static str {
        NAMES[self.mss_number() as usize - 1]
    }

    /// The type called `name` (see [`ShipType::name`]).
    ///
    /// # Errors
    /// [`Error::UnknownName`] for any other name.
    pub fn from_name(name: &str) -> Result<Self> {
        NAMES
            .iter()
            .position(|n| *n == name)
            .map(|i| Self::ALL[i])
            .ok_or(Error::UnknownName {
                name: "ship_type",
                expected: "one of car_carrier, cargo_loaded, cargo_container_on_deck, \
                           container_ship_loaded, destroyer, diving_support, drilling_vessel, \
                           ferry, fishing_vessel, lng_tanker, offshore_supply, passenger_liner, \
                           research_vessel, speed_boat, tanker_loaded, tanker_ballast, tender",
            })
    }

    /// Blendermann's parameters for this type: Blendermann's (1994) table of parameters per
    /// ship type, as tabulated in Fossen (2021, §10.1.2) and MSS `blendermann94` (for the
    /// drilling vessel, whose
    /// longitudinal coefficients Blendermann gives as ranges, 0.70–1.00 and 0.75–1.10, the
    /// mid-range values as in MSS).
    pub fn parameters(self) -> BlendermannParameters {
        let r = BLENDERMANN_TABLE[self.mss_number() as usize - 1];
        BlendermannParameters {
            cd_t: r[0],
            cd_l_af_bow: r[1],
            cd_l_af_stern: r[2],
            delta: r[3],
            kappa: r[4],
        }
    }
}

const NAMES: [&str; 17] = [
    "car_carrier",
    "cargo_loaded",
    "cargo_container_on_deck",
    "container_ship_loaded",
    "destroyer",
    "diving_support",
    "drilling_vessel",
    "ferry",
    "fishing_vessel",
    "lng_tanker",
    "offshore_supply",
    "passenger_liner",
    "research_vessel",
    "speed_boat",
    "tanker_loaded",
    "tanker_ballast",
    "tender",
];

/// Blendermann's (1994) table: `[CD_t, CD_l,AF(0), CD_l,AF(π), δ, κ]` per ship type, in the
/// order of [`ShipType::ALL`].
pub const BLENDERMANN_TABLE: [[f64; 5]; 17] = [
    [0.95, 0.55, 0.60, 0.80, 1.2],
    [0.85, 0.65, 0.55, 0.40, 1.7],
    [0.85, 0.55, 0.50, 0.40, 1.4],
    [0.90, 0.55, 0.55, 0.40, 1.4],
    [0.85, 0.60, 0.65, 0.65, 1.1],
    [0.90, 0.60, 0.80, 0.55, 1.7],
    [1.00, 0.85, 0.925, 0.10, 1.7],
    [0.90, 0.45, 0.50, 0.80, 1.1],
    [0.95, 0.70, 0.70, 0.40, 1.1],
    [0.70, 0.60, 0.65, 0.50, 1.1],
    [0.90, 0.55, 0.80, 0.55, 1.2],
    [0.90, 0.40, 0.40, 0.80, 1.2],
    [0.85, 0.55, 0.65, 0.60, 1.4],
    [0.90, 0.55, 0.60, 0.60, 1.1],
    [0.70, 0.90, 0.55, 0.40, 3.1],
    [0.70, 0.75, 0.55, 0.40, 2.2],
    [0.85, 0.55, 0.55, 0.65, 1.1],
];

/// A vessel of one of Blendermann's types with its areas and centroid (see the
/// [module](self) docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Blendermann<T: Real = f64> {
    p: [T; 5],
    areas: WindAreas<T>,
    /// `κ s_H / H_M`.
    roll_factor: T,
    /// `s_L / L_oa`.
    yaw_arm: T,
    /// `A_F / A_L`.
    area_ratio: T,
}

impl<T: Real> Blendermann<T> {
    /// A vessel of type `ship`, frontal and lateral projected areas `A_F, A_L > 0` (m²), centroid
    /// height `s_H` above the waterline (m) and longitudinal position `s_L` from the main section
    /// (m, positive forward), length overall `L_oa > 0` (m) (MSS `blendermann94`'s
    /// `AFw, ALw, sH, sL, Loa, vessel_no`).
    ///
    /// # Errors
    /// [`Error::NonFinite`] / [`Error::OutOfRange`] for a non-finite or non-positive parameter.
    pub fn new(
        ship: ShipType,
        frontal_area: T,
        lateral_area: T,
        centroid_height: T,
        centroid_longitudinal: T,
        length_overall: T,
    ) -> Result<Self> {
        Self::with_parameters(
            ship.parameters(),
            frontal_area,
            lateral_area,
            centroid_height,
            centroid_longitudinal,
            length_overall,
        )
    }

    /// As [`Blendermann::new`] with the parameters given directly (another ship, or one of
    /// Blendermann's ranges).
    ///
    /// # Errors
    /// As [`Blendermann::new`]; [`Error::OutOfRange`] for `CD_t, CD_l,AF ≤ 0`, `δ, κ < 0`.
    pub fn with_parameters(
        p: BlendermannParameters,
        frontal_area: T,
        lateral_area: T,
        centroid_height: T,
        centroid_longitudinal: T,
        length_overall: T,
    ) -> Result<Self> {
        positive("cd_t", p.cd_t)?;
        positive("cd_l_af_bow", p.cd_l_af_bow)?;
        positive("cd_l_af_stern", p.cd_l_af_stern)?;
        for (name, v) in [("delta", p.delta), ("kappa", p.kappa)] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(Error::OutOfRange {
                    name,
                    value: v,
                    expected: "finite and >= 0",
                });
            }
        }
        for (name, v) in [
            ("centroid_height", centroid_height),
            ("centroid_longitudinal", centroid_longitudinal),
        ] {
            if !v.is_finite() {
                return Err(Error::NonFinite { name });
            }
        }
        let af = positive("frontal_area", frontal_area)?;
        let al = positive("lateral_area", lateral_area)?;
        let l = positive("length_overall", length_overall)?;
        let hm = al / l;
        Ok(Self {
            p: [
                cst(p.cd_t),
                cst(p.cd_l_af_bow),
                cst(p.cd_l_af_stern),
                cst(p.delta),
                cst(p.kappa),
            ],
            areas: WindAreas::new(af, al, l, hm)?,
            roll_factor: cst::<T>(p.kappa) * centroid_height / hm,
            yaw_arm: centroid_longitudinal / l,
            area_ratio: af / al,
        })
    }
}

impl<T: Real> WindCoefficientModel<T> for Blendermann<T> {
    /// Blendermann's coefficients at `γ_rw` (rad), wrapped to `(−π, π]`.
    fn coefficients(&self, gamma_rw: T) -> Result<WindCoefficients<T>> {
        let g = wrap_angle(finite_angle(gamma_rw)?);
        let a = g.abs();
        let [cdt, bow, stern, delta, _] = self.p;
        let cdl_af = if a <= T::frac_pi_2() { bow } else { stern };
        let cdl = cdl_af * self.area_ratio;
        let s2 = (g + g).sin();
        let den = T::one() - cst::<T>(0.5) * delta * (T::one() - cdl / cdt) * s2 * s2;
        let (s, c) = g.sin_cos();
        let cy = cdt * s / den;
        Ok(WindCoefficients {
            cx: -cdl_af * c / den,
            cy,
            ck: self.roll_factor * cy,
            cn: (self.yaw_arm - cst::<T>(0.18) * (a - T::frac_pi_2())) * cy,
        })
    }

    fn areas(&self) -> &WindAreas<T> {
        &self.areas
    }
}
