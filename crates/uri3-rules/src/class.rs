//! Polar classes PC1 to PC7 (UR I3 2007, I3.1 and I3.4.2 Table 1).

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

use crate::error::Uri3Error;

/// An IACS polar class, PC1 (year-round operation in all polar waters) to PC7 (summer/autumn
/// operation in thin first-year ice), UR I3 2007 I3.1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum IceClass {
    /// Polar class 1.
    PC1,
    /// Polar class 2.
    PC2,
    /// Polar class 3.
    PC3,
    /// Polar class 4.
    PC4,
    /// Polar class 5.
    PC5,
    /// Polar class 6.
    PC6,
    /// Polar class 7.
    PC7,
}

impl IceClass {
    /// All classes, PC1 first (the most severe).
    pub const ALL: [IceClass; 7] = [
        IceClass::PC1,
        IceClass::PC2,
        IceClass::PC3,
        IceClass::PC4,
        IceClass::PC5,
        IceClass::PC6,
        IceClass::PC7,
    ];

    /// Zero-based position in [`IceClass::ALL`] (PC1 is 0).
    pub fn index(self) -> usize {
        self as usize
    }

    /// The class with number `number` (1 to 7).
    pub fn from_number(number: u32) -> Result<Self, Uri3Error> {
        match number {
            1..=7 => Ok(Self::ALL[number as usize - 1]),
            _ => Err(Uri3Error::UnknownClass {
                name: number.to_string(),
            }),
        }
    }

    /// The class number, 1 for PC1 to 7 for PC7.
    pub fn number(self) -> u32 {
        self as u32 + 1
    }
}

impl fmt::Display for IceClass {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "PC{}", self.number())
    }
}

impl FromStr for IceClass {
    type Err = Uri3Error;

    /// Parses `PC5`, `pc5`, `PC 5` or `5`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let unknown = || Uri3Error::UnknownClass {
            name: s.to_string(),
        };
        let trimmed = s.trim();
        let digits = match trimmed.get(..2) {
            Some(prefix) if prefix.eq_ignore_ascii_case("pc") => trimmed[2..].trim_start(),
            _ => trimmed,
        };
        let number: u32 = digits.parse().map_err(|_| unknown())?;
        Self::from_number(number).map_err(|_| unknown())
    }
}
