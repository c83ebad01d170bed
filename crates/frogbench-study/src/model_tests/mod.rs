//! Tests of the models (`frogbench-models`) that read or write the repository's files: the
//! CONTACT fixtures on crossing noses, the measured S&C benchmark crossing, the CONTACT
//! testbank's slice sets, and the reference plots in `docs/plots/`. They read those files with
//! this crate's readers (`profile_io`, `csvfile`), which the models no longer hold; the modules
//! mirror the models' paths (`model_tests::contact::oracle_tests` tests
//! `frogbench_models::contact`).

pub(crate) mod contact {
    //! The wheel-rail contact against CONTACT's reference results.
    pub(crate) mod fixtures;
    mod oracle_tests;
    mod uk_oracle_tests;
}

mod geometry {
    //! The crossing geometry on measured slices, and its reference plots.
    mod measured_split {
        //! The split of one-polyline slices into nose and wing rail.
        mod field_tests;
        mod tests;
    }
    mod plot;
    mod tests;
}

mod profile {
    //! The rail head library.
    mod rail {
        //! The rail heads against a measured rail.
        mod tests;
    }
}
