//! Status plumbing: inside the instance every call returns `Result<Fmi2Res, Fmi2Error>`; the conversion to
//! `fmi2Status` happens once, at the boundary. The order of the variants is "worst status wins".

use crate::sys::fmi2Status;

/// The successful outcomes of a call.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Fmi2Res {
    OK,
    Warning,
}

/// The failed outcomes of a call.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Fmi2Error {
    /// The step could not be completed; the last good state is kept (`fmi2Discard`).
    Discard,
    /// Bad argument or illegal call sequence (`fmi2Error`).
    Error,
    /// The instance is unusable (`fmi2Fatal`).
    Fatal,
}

/// The result type of every instance method.
pub type Fmi2Result = Result<Fmi2Res, Fmi2Error>;

/// Map an instance result to the C status.
pub fn to_status(result: Fmi2Result) -> fmi2Status {
    match result {
        Ok(Fmi2Res::OK) => fmi2Status::fmi2OK,
        Ok(Fmi2Res::Warning) => fmi2Status::fmi2Warning,
        Err(Fmi2Error::Discard) => fmi2Status::fmi2Discard,
        Err(Fmi2Error::Error) => fmi2Status::fmi2Error,
        Err(Fmi2Error::Fatal) => fmi2Status::fmi2Fatal,
    }
}

/// The worse of two results (for calls that touch several variables).
pub fn worst(a: Fmi2Result, b: Fmi2Result) -> Fmi2Result {
    match (a, b) {
        (Err(x), Err(y)) => Err(x.max(y)),
        (Err(x), Ok(_)) | (Ok(_), Err(x)) => Err(x),
        (Ok(x), Ok(y)) => Ok(x.max(y)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn worst_status_wins() {
        assert_eq!(
            worst(Ok(Fmi2Res::OK), Ok(Fmi2Res::Warning)),
            Ok(Fmi2Res::Warning)
        );
        assert_eq!(
            worst(Ok(Fmi2Res::Warning), Err(Fmi2Error::Discard)),
            Err(Fmi2Error::Discard)
        );
        assert_eq!(
            worst(Err(Fmi2Error::Error), Err(Fmi2Error::Discard)),
            Err(Fmi2Error::Error)
        );
        assert_eq!(to_status(Err(Fmi2Error::Fatal)), fmi2Status::fmi2Fatal);
    }
}
