//! Enumerations of the protocol. Every enum is open: a value the spec does not name decodes
//! to `Unknown(value)`, so nothing on the wire is lost.
//!
//! Generated from spec/gcu-v2.0.2.yaml (document V2.0.2, protocol V0.1) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0

use core::hash::{Hash, Hasher};

/// Pod operating mode (GCU byte 5). The modes are entered with the order of the same code.
///
/// Equality compares the raw values: `Unknown(v)` equals the named variant of `v`.
#[derive(Debug, Clone, Copy)]
pub enum PodMode {
    /// 0x10: FPV (renamed angle control 1 in V2.0.5, angle control in V2.0.6)
    Fpv,
    /// 0x11: Head lock
    HeadLock,
    /// 0x12: Head follow
    HeadFollow,
    /// 0x13: Orthoview
    Orthoview,
    /// 0x14: Euler angle control
    EulerControl,
    /// 0x16: Gaze
    Gaze,
    /// 0x17: Track
    Track,
    /// A value the spec does not name, kept as is.
    Unknown(u8),
}

impl PodMode {
    /// The named values, in spec order.
    pub const ALL: [Self; 7] = [
        Self::Fpv,
        Self::HeadLock,
        Self::HeadFollow,
        Self::Orthoview,
        Self::EulerControl,
        Self::Gaze,
        Self::Track,
    ];

    /// The value of a raw u8 (never fails: unnamed values are `Unknown`).
    pub const fn from_raw(raw: u8) -> Self {
        match raw {
            0x10 => Self::Fpv,
            0x11 => Self::HeadLock,
            0x12 => Self::HeadFollow,
            0x13 => Self::Orthoview,
            0x14 => Self::EulerControl,
            0x16 => Self::Gaze,
            0x17 => Self::Track,
            other => Self::Unknown(other),
        }
    }

    /// The raw u8 of this value.
    pub const fn raw(self) -> u8 {
        match self {
            Self::Fpv => 0x10,
            Self::HeadLock => 0x11,
            Self::HeadFollow => 0x12,
            Self::Orthoview => 0x13,
            Self::EulerControl => 0x14,
            Self::Gaze => 0x16,
            Self::Track => 0x17,
            Self::Unknown(raw) => raw,
        }
    }

    /// The spec's name of the value (`"fpv"`), or `None` when the spec does not name it.
    pub const fn name(self) -> Option<&'static str> {
        match Self::from_raw(self.raw()) {
            Self::Fpv => Some("fpv"),
            Self::HeadLock => Some("head_lock"),
            Self::HeadFollow => Some("head_follow"),
            Self::Orthoview => Some("orthoview"),
            Self::EulerControl => Some("euler_control"),
            Self::Gaze => Some("gaze"),
            Self::Track => Some("track"),
            Self::Unknown(_) => None,
        }
    }

    /// True when the spec names this value.
    pub const fn is_known(self) -> bool {
        self.name().is_some()
    }
}

impl Default for PodMode {
    /// The value 0.
    fn default() -> Self {
        Self::from_raw(0)
    }
}

impl From<u8> for PodMode {
    fn from(raw: u8) -> Self {
        Self::from_raw(raw)
    }
}

impl From<PodMode> for u8 {
    fn from(value: PodMode) -> Self {
        value.raw()
    }
}

impl PartialEq for PodMode {
    fn eq(&self, other: &Self) -> bool {
        self.raw() == other.raw()
    }
}

impl Eq for PodMode {}

impl Hash for PodMode {
    fn hash<H: Hasher>(&self, state: &mut H) {
        self.raw().hash(state);
    }
}

/// Request code of sub frame (host byte 30): the header of the sub frame the GCU should
/// return.
///
/// Equality compares the raw values: `Unknown(v)` equals the named variant of `v`.
#[derive(Debug, Clone, Copy)]
pub enum SubRequest {
    /// 0x00: No sub frame requested (an illegal header: the GCU answers with bytes 37-68 all 0x00)
    None,
    /// 0x01: The GCU sub frame with header 0x01
    SubFrame1,
    /// A value the spec does not name, kept as is.
    Unknown(u8),
}

impl SubRequest {
    /// The named values, in spec order.
    pub const ALL: [Self; 2] = [Self::None, Self::SubFrame1];

    /// The value of a raw u8 (never fails: unnamed values are `Unknown`).
    pub const fn from_raw(raw: u8) -> Self {
        match raw {
            0x00 => Self::None,
            0x01 => Self::SubFrame1,
            other => Self::Unknown(other),
        }
    }

    /// The raw u8 of this value.
    pub const fn raw(self) -> u8 {
        match self {
            Self::None => 0x00,
            Self::SubFrame1 => 0x01,
            Self::Unknown(raw) => raw,
        }
    }

    /// The spec's name of the value (`"none"`), or `None` when the spec does not name it.
    pub const fn name(self) -> Option<&'static str> {
        match Self::from_raw(self.raw()) {
            Self::None => Some("none"),
            Self::SubFrame1 => Some("sub_frame_1"),
            Self::Unknown(_) => None,
        }
    }

    /// True when the spec names this value.
    pub const fn is_known(self) -> bool {
        self.name().is_some()
    }
}

impl Default for SubRequest {
    /// The value 0 (`None`).
    fn default() -> Self {
        Self::from_raw(0)
    }
}

impl From<u8> for SubRequest {
    fn from(raw: u8) -> Self {
        Self::from_raw(raw)
    }
}

impl From<SubRequest> for u8 {
    fn from(value: SubRequest) -> Self {
        value.raw()
    }
}

impl PartialEq for SubRequest {
    fn eq(&self, other: &Self) -> bool {
        self.raw() == other.raw()
    }
}

impl Eq for SubRequest {}

impl Hash for SubRequest {
    fn hash<H: Hasher>(&self, state: &mut H) {
        self.raw().hash(state);
    }
}

/// Pod code (GCU byte 40), Appendix 7. Suffixes: (T) thermometry type; (TA) thermometry
/// type + AI core; (V) view type; (VA) view type + AI core.
///
/// Equality compares the raw values: `Unknown(v)` equals the named variant of `v`.
#[derive(Debug, Clone, Copy)]
pub enum PodCode {
    /// 0x00: Z-6A
    Z6a,
    /// 0x02: Z-6C
    Z6c,
    /// 0x19: Z-8RB
    Z8rb,
    /// 0x1A: Z-8RC
    Z8rc,
    /// 0x1F: Z-9B\_V3
    Z9bV3,
    /// 0x28: D-80AI
    D80ai,
    /// 0x29: D-90AI
    D90ai,
    /// 0x2C: D-80Pro
    D80pro,
    /// 0x2D: D-90Pro(TA)
    D90proTa,
    /// 0x31: Z-1Pro
    Z1pro,
    /// 0x32: Z-1Mini
    Z1mini,
    /// 0x34: Z-2Mini
    Z2mini,
    /// 0x35: D-125AI(T)
    D125aiT,
    /// 0x37: D-90DE
    D90de,
    /// 0x39: D-125AI(V)
    D125aiV,
    /// 0x3A: Z-9B\_V4(T)
    Z9bV4T,
    /// 0x3B: Z-9B\_V4(V)
    Z9bV4V,
    /// 0x3C: D-90Pro(VA)
    D90proVa,
    /// 0x3D: D-90Pro(T)
    D90proT,
    /// 0x3E: D-90Pro(V)
    D90proV,
    /// A value the spec does not name, kept as is.
    Unknown(u8),
}

impl PodCode {
    /// The named values, in spec order.
    pub const ALL: [Self; 20] = [
        Self::Z6a,
        Self::Z6c,
        Self::Z8rb,
        Self::Z8rc,
        Self::Z9bV3,
        Self::D80ai,
        Self::D90ai,
        Self::D80pro,
        Self::D90proTa,
        Self::Z1pro,
        Self::Z1mini,
        Self::Z2mini,
        Self::D125aiT,
        Self::D90de,
        Self::D125aiV,
        Self::Z9bV4T,
        Self::Z9bV4V,
        Self::D90proVa,
        Self::D90proT,
        Self::D90proV,
    ];

    /// The value of a raw u8 (never fails: unnamed values are `Unknown`).
    pub const fn from_raw(raw: u8) -> Self {
        match raw {
            0x00 => Self::Z6a,
            0x02 => Self::Z6c,
            0x19 => Self::Z8rb,
            0x1A => Self::Z8rc,
            0x1F => Self::Z9bV3,
            0x28 => Self::D80ai,
            0x29 => Self::D90ai,
            0x2C => Self::D80pro,
            0x2D => Self::D90proTa,
            0x31 => Self::Z1pro,
            0x32 => Self::Z1mini,
            0x34 => Self::Z2mini,
            0x35 => Self::D125aiT,
            0x37 => Self::D90de,
            0x39 => Self::D125aiV,
            0x3A => Self::Z9bV4T,
            0x3B => Self::Z9bV4V,
            0x3C => Self::D90proVa,
            0x3D => Self::D90proT,
            0x3E => Self::D90proV,
            other => Self::Unknown(other),
        }
    }

    /// The raw u8 of this value.
    pub const fn raw(self) -> u8 {
        match self {
            Self::Z6a => 0x00,
            Self::Z6c => 0x02,
            Self::Z8rb => 0x19,
            Self::Z8rc => 0x1A,
            Self::Z9bV3 => 0x1F,
            Self::D80ai => 0x28,
            Self::D90ai => 0x29,
            Self::D80pro => 0x2C,
            Self::D90proTa => 0x2D,
            Self::Z1pro => 0x31,
            Self::Z1mini => 0x32,
            Self::Z2mini => 0x34,
            Self::D125aiT => 0x35,
            Self::D90de => 0x37,
            Self::D125aiV => 0x39,
            Self::Z9bV4T => 0x3A,
            Self::Z9bV4V => 0x3B,
            Self::D90proVa => 0x3C,
            Self::D90proT => 0x3D,
            Self::D90proV => 0x3E,
            Self::Unknown(raw) => raw,
        }
    }

    /// The spec's name of the value (`"z_6a"`), or `None` when the spec does not name it.
    pub const fn name(self) -> Option<&'static str> {
        match Self::from_raw(self.raw()) {
            Self::Z6a => Some("z_6a"),
            Self::Z6c => Some("z_6c"),
            Self::Z8rb => Some("z_8rb"),
            Self::Z8rc => Some("z_8rc"),
            Self::Z9bV3 => Some("z_9b_v3"),
            Self::D80ai => Some("d_80ai"),
            Self::D90ai => Some("d_90ai"),
            Self::D80pro => Some("d_80pro"),
            Self::D90proTa => Some("d_90pro_ta"),
            Self::Z1pro => Some("z_1pro"),
            Self::Z1mini => Some("z_1mini"),
            Self::Z2mini => Some("z_2mini"),
            Self::D125aiT => Some("d_125ai_t"),
            Self::D90de => Some("d_90de"),
            Self::D125aiV => Some("d_125ai_v"),
            Self::Z9bV4T => Some("z_9b_v4_t"),
            Self::Z9bV4V => Some("z_9b_v4_v"),
            Self::D90proVa => Some("d_90pro_va"),
            Self::D90proT => Some("d_90pro_t"),
            Self::D90proV => Some("d_90pro_v"),
            Self::Unknown(_) => None,
        }
    }

    /// True when the spec names this value.
    pub const fn is_known(self) -> bool {
        self.name().is_some()
    }

    /// The model name as the document spells it (Appendix 7), or `None` for an unknown code.
    ///
    /// ```
    /// use xfgcu::v0_1::PodCode;
    /// assert_eq!(PodCode::from_raw(41).model_name(), Some("D-90AI"));
    /// assert_eq!(PodCode::from_raw(1).model_name(), None);
    /// ```
    pub const fn model_name(self) -> Option<&'static str> {
        match Self::from_raw(self.raw()) {
            Self::Z6a => Some("Z-6A"),
            Self::Z6c => Some("Z-6C"),
            Self::Z8rb => Some("Z-8RB"),
            Self::Z8rc => Some("Z-8RC"),
            Self::Z9bV3 => Some("Z-9B_V3"),
            Self::D80ai => Some("D-80AI"),
            Self::D90ai => Some("D-90AI"),
            Self::D80pro => Some("D-80Pro"),
            Self::D90proTa => Some("D-90Pro(TA)"),
            Self::Z1pro => Some("Z-1Pro"),
            Self::Z1mini => Some("Z-1Mini"),
            Self::Z2mini => Some("Z-2Mini"),
            Self::D125aiT => Some("D-125AI(T)"),
            Self::D90de => Some("D-90DE"),
            Self::D125aiV => Some("D-125AI(V)"),
            Self::Z9bV4T => Some("Z-9B_V4(T)"),
            Self::Z9bV4V => Some("Z-9B_V4(V)"),
            Self::D90proVa => Some("D-90Pro(VA)"),
            Self::D90proT => Some("D-90Pro(T)"),
            Self::D90proV => Some("D-90Pro(V)"),
            Self::Unknown(_) => None,
        }
    }
}

impl Default for PodCode {
    /// The value 0 (`Z6a`).
    fn default() -> Self {
        Self::from_raw(0)
    }
}

impl From<u8> for PodCode {
    fn from(raw: u8) -> Self {
        Self::from_raw(raw)
    }
}

impl From<PodCode> for u8 {
    fn from(value: PodCode) -> Self {
        value.raw()
    }
}

impl PartialEq for PodCode {
    fn eq(&self, other: &Self) -> bool {
        self.raw() == other.raw()
    }
}

impl Eq for PodCode {}

impl Hash for PodCode {
    fn hash<H: Hasher>(&self, state: &mut H) {
        self.raw().hash(state);
    }
}

/// On off
///
/// Equality compares the raw values: `Unknown(v)` equals the named variant of `v`.
#[derive(Debug, Clone, Copy)]
pub enum OnOff {
    /// 0x00
    Off,
    /// 0x01
    On,
    /// A value the spec does not name, kept as is.
    Unknown(u8),
}

impl OnOff {
    /// The named values, in spec order.
    pub const ALL: [Self; 2] = [Self::Off, Self::On];

    /// The value of a raw u8 (never fails: unnamed values are `Unknown`).
    pub const fn from_raw(raw: u8) -> Self {
        match raw {
            0x00 => Self::Off,
            0x01 => Self::On,
            other => Self::Unknown(other),
        }
    }

    /// The raw u8 of this value.
    pub const fn raw(self) -> u8 {
        match self {
            Self::Off => 0x00,
            Self::On => 0x01,
            Self::Unknown(raw) => raw,
        }
    }

    /// The spec's name of the value (`"off"`), or `None` when the spec does not name it.
    pub const fn name(self) -> Option<&'static str> {
        match Self::from_raw(self.raw()) {
            Self::Off => Some("off"),
            Self::On => Some("on"),
            Self::Unknown(_) => None,
        }
    }

    /// True when the spec names this value.
    pub const fn is_known(self) -> bool {
        self.name().is_some()
    }
}

impl Default for OnOff {
    /// The value 0 (`Off`).
    fn default() -> Self {
        Self::from_raw(0)
    }
}

impl From<u8> for OnOff {
    fn from(raw: u8) -> Self {
        Self::from_raw(raw)
    }
}

impl From<OnOff> for u8 {
    fn from(value: OnOff) -> Self {
        value.raw()
    }
}

impl PartialEq for OnOff {
    fn eq(&self, other: &Self) -> bool {
        self.raw() == other.raw()
    }
}

impl Eq for OnOff {}

impl Hash for OnOff {
    fn hash<H: Hasher>(&self, state: &mut H) {
        self.raw().hash(state);
    }
}

/// Track action
///
/// Equality compares the raw values: `Unknown(v)` equals the named variant of `v`.
#[derive(Debug, Clone, Copy)]
pub enum TrackAction {
    /// 0x00: Exit tracking
    Exit,
    /// 0x01: Start tracking
    Start,
    /// A value the spec does not name, kept as is.
    Unknown(u8),
}

impl TrackAction {
    /// The named values, in spec order.
    pub const ALL: [Self; 2] = [Self::Exit, Self::Start];

    /// The value of a raw u8 (never fails: unnamed values are `Unknown`).
    pub const fn from_raw(raw: u8) -> Self {
        match raw {
            0x00 => Self::Exit,
            0x01 => Self::Start,
            other => Self::Unknown(other),
        }
    }

    /// The raw u8 of this value.
    pub const fn raw(self) -> u8 {
        match self {
            Self::Exit => 0x00,
            Self::Start => 0x01,
            Self::Unknown(raw) => raw,
        }
    }

    /// The spec's name of the value (`"exit"`), or `None` when the spec does not name it.
    pub const fn name(self) -> Option<&'static str> {
        match Self::from_raw(self.raw()) {
            Self::Exit => Some("exit"),
            Self::Start => Some("start"),
            Self::Unknown(_) => None,
        }
    }

    /// True when the spec names this value.
    pub const fn is_known(self) -> bool {
        self.name().is_some()
    }
}

impl Default for TrackAction {
    /// The value 0 (`Exit`).
    fn default() -> Self {
        Self::from_raw(0)
    }
}

impl From<u8> for TrackAction {
    fn from(raw: u8) -> Self {
        Self::from_raw(raw)
    }
}

impl From<TrackAction> for u8 {
    fn from(value: TrackAction) -> Self {
        value.raw()
    }
}

impl PartialEq for TrackAction {
    fn eq(&self, other: &Self) -> bool {
        self.raw() == other.raw()
    }
}

impl Eq for TrackAction {}

impl Hash for TrackAction {
    fn hash<H: Hasher>(&self, state: &mut H) {
        self.raw().hash(state);
    }
}

/// Night vision mode
///
/// Equality compares the raw values: `Unknown(v)` equals the named variant of `v`.
#[derive(Debug, Clone, Copy)]
pub enum NightVisionMode {
    /// 0x00
    Off,
    /// 0x01
    On,
    /// 0x02
    Auto,
    /// A value the spec does not name, kept as is.
    Unknown(u8),
}

impl NightVisionMode {
    /// The named values, in spec order.
    pub const ALL: [Self; 3] = [Self::Off, Self::On, Self::Auto];

    /// The value of a raw u8 (never fails: unnamed values are `Unknown`).
    pub const fn from_raw(raw: u8) -> Self {
        match raw {
            0x00 => Self::Off,
            0x01 => Self::On,
            0x02 => Self::Auto,
            other => Self::Unknown(other),
        }
    }

    /// The raw u8 of this value.
    pub const fn raw(self) -> u8 {
        match self {
            Self::Off => 0x00,
            Self::On => 0x01,
            Self::Auto => 0x02,
            Self::Unknown(raw) => raw,
        }
    }

    /// The spec's name of the value (`"off"`), or `None` when the spec does not name it.
    pub const fn name(self) -> Option<&'static str> {
        match Self::from_raw(self.raw()) {
            Self::Off => Some("off"),
            Self::On => Some("on"),
            Self::Auto => Some("auto"),
            Self::Unknown(_) => None,
        }
    }

    /// True when the spec names this value.
    pub const fn is_known(self) -> bool {
        self.name().is_some()
    }
}

impl Default for NightVisionMode {
    /// The value 0 (`Off`).
    fn default() -> Self {
        Self::from_raw(0)
    }
}

impl From<u8> for NightVisionMode {
    fn from(raw: u8) -> Self {
        Self::from_raw(raw)
    }
}

impl From<NightVisionMode> for u8 {
    fn from(value: NightVisionMode) -> Self {
        value.raw()
    }
}

impl PartialEq for NightVisionMode {
    fn eq(&self, other: &Self) -> bool {
        self.raw() == other.raw()
    }
}

impl Eq for NightVisionMode {}

impl Hash for NightVisionMode {
    fn hash<H: Hasher>(&self, state: &mut H) {
        self.raw().hash(state);
    }
}

/// Ranging mode
///
/// Equality compares the raw values: `Unknown(v)` equals the named variant of `v`.
#[derive(Debug, Clone, Copy)]
pub enum RangingMode {
    /// 0x00: Ranging off
    Off,
    /// 0x02: Ranging on (0x02, not 0x01: table and example agree)
    On,
    /// A value the spec does not name, kept as is.
    Unknown(u8),
}

impl RangingMode {
    /// The named values, in spec order.
    pub const ALL: [Self; 2] = [Self::Off, Self::On];

    /// The value of a raw u8 (never fails: unnamed values are `Unknown`).
    pub const fn from_raw(raw: u8) -> Self {
        match raw {
            0x00 => Self::Off,
            0x02 => Self::On,
            other => Self::Unknown(other),
        }
    }

    /// The raw u8 of this value.
    pub const fn raw(self) -> u8 {
        match self {
            Self::Off => 0x00,
            Self::On => 0x02,
            Self::Unknown(raw) => raw,
        }
    }

    /// The spec's name of the value (`"off"`), or `None` when the spec does not name it.
    pub const fn name(self) -> Option<&'static str> {
        match Self::from_raw(self.raw()) {
            Self::Off => Some("off"),
            Self::On => Some("on"),
            Self::Unknown(_) => None,
        }
    }

    /// True when the spec names this value.
    pub const fn is_known(self) -> bool {
        self.name().is_some()
    }
}

impl Default for RangingMode {
    /// The value 0 (`Off`).
    fn default() -> Self {
        Self::from_raw(0)
    }
}

impl From<u8> for RangingMode {
    fn from(raw: u8) -> Self {
        Self::from_raw(raw)
    }
}

impl From<RangingMode> for u8 {
    fn from(value: RangingMode) -> Self {
        value.raw()
    }
}

impl PartialEq for RangingMode {
    fn eq(&self, other: &Self) -> bool {
        self.raw() == other.raw()
    }
}

impl Eq for RangingMode {}

impl Hash for RangingMode {
    fn hash<H: Hasher>(&self, state: &mut H) {
        self.raw().hash(state);
    }
}

/// The model name of a pod code (Appendix 7), or `None` for an unknown code.
///
/// ```
/// assert_eq!(xfgcu::v0_1::model_name(41), Some("D-90AI"));
/// ```
pub const fn model_name(pod_code: u8) -> Option<&'static str> {
    PodCode::from_raw(pod_code).model_name()
}

/// A camera bitmask (KK in parameters, NN in failed execution states): bit n set tags
/// camera n+1.
///
/// ```
/// use xfgcu::v0_1::CameraMask;
/// let both = CameraMask::CAMERA_1 | CameraMask::CAMERA_2;
/// assert_eq!(both.0, 0x03);
/// assert!(both.contains(CameraMask::CAMERA_2));
/// assert_eq!(both.cameras().collect::<Vec<_>>(), [1, 2]);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct CameraMask(pub u8);

impl CameraMask {
    /// No camera.
    pub const NONE: Self = Self(0);
    /// Bit 0: Camera 1: the visible-light zoom camera by default.
    pub const CAMERA_1: Self = Self(0x01);
    /// Bit 1: Camera 2: the thermal camera by default.
    pub const CAMERA_2: Self = Self(0x02);
    /// Bit 2: Camera 3.
    pub const CAMERA_3: Self = Self(0x04);
    /// Bit 3: Camera 4.
    pub const CAMERA_4: Self = Self(0x08);
    /// Bit 4: Camera 5.
    pub const CAMERA_5: Self = Self(0x10);
    /// Bit 5: Camera 6.
    pub const CAMERA_6: Self = Self(0x20);
    /// Bit 6: Camera 7.
    pub const CAMERA_7: Self = Self(0x40);
    /// Bit 7: Camera 8.
    pub const CAMERA_8: Self = Self(0x80);

    /// The mask of camera `n` (1-based), or `None` outside 1..=8.
    pub const fn camera(n: u8) -> Option<Self> {
        match n {
            1..=8 => Some(Self(1u8.wrapping_shl(n.wrapping_sub(1) as u32))),
            _ => None,
        }
    }

    /// True when every camera of `other` is in this mask.
    pub const fn contains(self, other: Self) -> bool {
        self.0 & other.0 == other.0
    }

    /// True when no camera is tagged.
    pub const fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// The 1-based numbers of the tagged cameras, in increasing order.
    pub fn cameras(self) -> impl Iterator<Item = u8> {
        (1u8..=8).filter(move |&n| Self::camera(n).is_some_and(|c| self.contains(c)))
    }
}

impl core::ops::BitOr for CameraMask {
    type Output = Self;
    fn bitor(self, rhs: Self) -> Self {
        Self(self.0 | rhs.0)
    }
}

impl core::ops::BitOrAssign for CameraMask {
    fn bitor_assign(&mut self, rhs: Self) {
        self.0 |= rhs.0;
    }
}

impl From<u8> for CameraMask {
    fn from(raw: u8) -> Self {
        Self(raw)
    }
}

impl From<CameraMask> for u8 {
    fn from(mask: CameraMask) -> Self {
        mask.0
    }
}
