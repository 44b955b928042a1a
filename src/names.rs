//! Names of the core enums, defined once per variant: `name()`, `ALL`, `FromStr`, `Display`
//! and serde all come from the one table in each `named_enum!`, so the wire, the CLI, the
//! manifest and every "one of ..." message agree by construction.

use std::fmt::Write as _;

/// A core enum whose variants each have one stable, lower-case name.
pub trait Named: Copy + Eq + 'static {
    /// What one value is, for messages: "scenario", "convention", ...
    const WHAT: &'static str;
    /// Every variant, in declaration order.
    const ALL: &'static [Self];

    fn name(self) -> &'static str;

    fn from_name(name: &str) -> Option<Self> {
        Self::ALL.iter().copied().find(|v| v.name() == name)
    }

    /// `"a", "b", "c"`: the choices as an error message lists them.
    fn choices() -> String {
        let mut out = String::new();
        for (i, v) in Self::ALL.iter().enumerate() {
            let sep = if i == 0 { "" } else { ", " };
            let _ = write!(out, "{sep}{:?}", v.name());
        }
        out
    }

    /// Parses `name`, or says which names exist.
    fn parse_name(name: &str) -> Result<Self, UnknownName> {
        Self::from_name(name).ok_or_else(|| UnknownName {
            what: Self::WHAT,
            given: name.to_owned(),
            choices: Self::choices(),
        })
    }
}

/// A name that no variant has.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown {what} {given:?}; one of {choices}")]
pub struct UnknownName {
    pub what: &'static str,
    pub given: String,
    pub choices: String,
}

/// Defines an enum whose variants carry their names:
///
/// ```ignore
/// named_enum! {
///     /// Doc comment.
///     #[derive(Default)]
///     pub enum Scenario: "scenario" {
///         #[default]
///         Hmd = "hmd",
///         Hmd2Imu = "hmd-2imu",
///     }
/// }
/// ```
///
/// adds `Clone, Copy, Debug, PartialEq, Eq, Hash`, the `Named` impl, inherent `ALL`,
/// `name()` and `from_name()`, `FromStr` (error: `UnknownName`), `Display`, and serde as the name.
#[macro_export]
macro_rules! named_enum {
    (
        $(#[$meta:meta])*
        $vis:vis enum $ty:ident : $what:literal {
            $( $(#[$vmeta:meta])* $variant:ident = $name:literal ),+ $(,)?
        }
    ) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        $vis enum $ty {
            $( $(#[$vmeta])* $variant ),+
        }

        impl $ty {
            /// Every variant, in declaration order.
            pub const ALL: &'static [$ty] = &[$($ty::$variant),+];

            /// The one name of this value (wire, CLI, manifest, messages).
            pub fn name(self) -> &'static str {
                match self {
                    $($ty::$variant => $name),+
                }
            }

            /// The value named `name`, if any.
            pub fn from_name(name: &str) -> Option<Self> {
                <$ty as $crate::names::Named>::from_name(name)
            }
        }

        impl $crate::names::Named for $ty {
            const WHAT: &'static str = $what;
            const ALL: &'static [$ty] = $ty::ALL;
            fn name(self) -> &'static str {
                $ty::name(self)
            }
        }

        impl ::std::str::FromStr for $ty {
            type Err = $crate::names::UnknownName;
            fn from_str(s: &str) -> Result<Self, Self::Err> {
                <$ty as $crate::names::Named>::parse_name(s)
            }
        }

        impl ::std::fmt::Display for $ty {
            fn fmt(&self, f: &mut ::std::fmt::Formatter<'_>) -> ::std::fmt::Result {
                f.write_str(self.name())
            }
        }

        impl ::serde::Serialize for $ty {
            fn serialize<S: ::serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                s.serialize_str(self.name())
            }
        }

        impl<'de> ::serde::Deserialize<'de> for $ty {
            fn deserialize<D: ::serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                let name = <::std::borrow::Cow<'de, str>>::deserialize(d)?;
                <$ty as $crate::names::Named>::parse_name(&name)
                    .map_err(<D::Error as ::serde::de::Error>::custom)
            }
        }
    };
}

/// `clap::ValueEnum` for named enums, so a flag accepts exactly the names (and `--help` lists
/// them). Implemented by the CLI side for the core's types, keeping clap out of the core.
#[macro_export]
macro_rules! value_enum_from_names {
    ($($ty:ty),+ $(,)?) => {$(
        impl ::clap::ValueEnum for $ty {
            fn value_variants<'a>() -> &'a [Self] {
                <$ty>::ALL
            }
            fn to_possible_value(&self) -> Option<::clap::builder::PossibleValue> {
                Some(::clap::builder::PossibleValue::new(self.name()))
            }
        }
    )+};
}

#[cfg(test)]
mod tests {
    use super::*;

    crate::named_enum! {
        enum Colour: "colour" {
            Red = "red",
            DarkBlue = "dark-blue",
        }
    }

    #[test]
    fn names_parse_print_and_serialise_alike() {
        for &c in Colour::ALL {
            assert_eq!(c.name().parse::<Colour>(), Ok(c));
            assert_eq!(c.to_string(), c.name());
            let json = serde_json::to_string(&c).unwrap();
            assert_eq!(json, format!("{:?}", c.name()));
            assert_eq!(serde_json::from_str::<Colour>(&json).unwrap(), c);
        }
        assert_eq!(Colour::choices(), r#""red", "dark-blue""#);
        assert_eq!(Colour::from_name("dark-blue"), Some(Colour::DarkBlue));
    }

    #[test]
    fn an_unknown_name_lists_the_choices() {
        let error = "green".parse::<Colour>().unwrap_err();
        assert_eq!(
            error.to_string(),
            r#"unknown colour "green"; one of "red", "dark-blue""#
        );
        let serde = serde_json::from_str::<Colour>("\"green\"").unwrap_err();
        assert!(serde.to_string().contains("one of"), "{serde}");
    }
}
