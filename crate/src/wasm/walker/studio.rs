//! The studio's reach into a page's walker: its core, for the session to play an edited model.

use super::{Core, Walker};

impl Walker {
    /// The core walker (the studio sets its edited model, `Session.editWalk`).
    pub(crate) fn core_mut(&mut self) -> &mut Core {
        &mut self.core
    }
}
