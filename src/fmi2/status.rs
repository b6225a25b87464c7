//! Status plumbing: inside the instance every call returns `Result<Fmi2Res, Fmi2Error>`; the conversion to
//! `fmi2Status` happens once, at the boundary.

use super::sys::fmi2Status;

/// The successful outcomes of a call.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fmi2Res {
    OK,
    Warning,
}

/// The failed outcomes of a call.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_result_maps_to_its_status() {
        assert_eq!(to_status(Ok(Fmi2Res::OK)), fmi2Status::fmi2OK);
        assert_eq!(to_status(Ok(Fmi2Res::Warning)), fmi2Status::fmi2Warning);
        assert_eq!(to_status(Err(Fmi2Error::Discard)), fmi2Status::fmi2Discard);
        assert_eq!(to_status(Err(Fmi2Error::Error)), fmi2Status::fmi2Error);
        assert_eq!(to_status(Err(Fmi2Error::Fatal)), fmi2Status::fmi2Fatal);
    }
}
