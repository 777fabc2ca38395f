//! Enumerations of the protocol. Every enum is open: a value the spec does not name decodes
//! to `Unknown(value)`, so nothing on the wire is lost.
//!
//! Generated from spec/gcu-v2.0.2.yaml (document V2.0.2, protocol V0.1) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
//!
//! An enum the newest version (v0_2) has with the same name, values and value names
//! is that version's type (generator/model.py `Spec.enum_like`), as is the camera mask when
//! the cameras are the same.

pub use crate::v0_2::{
    CameraMask, NightVisionMode, OnOff, PodCode, RangingMode, SubRequest, TrackAction, model_name,
};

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
