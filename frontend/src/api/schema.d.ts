/**
 * Types of the Spinlab HTTP API, generated from frontend/openapi.json by openapi-typescript.
 * Do not edit: run `npm run gen:api` after the backend schema changes.
 */

export interface paths {
    "/api/v1/datasets": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /**
         * List Datasets
         * @description List stored datasets, newest first.
         */
        get: operations["list_datasets_api_v1_datasets_get"];
        put?: never;
        /**
         * Upload a measurement log
         * @description Upload a measurement log of ω₁ (CSV or JSON; formats in the API description).
         *
         *     The original bytes are stored with their sha256. A rejected file stores nothing and gets a
         *     problem+json answer naming the line, column or field: 422 for content, 413 over the size limit.
         *
         *
         *     A log holds ω₁, the spin rate about the longitudinal axis, measured over one or more
         *     free-motion intervals (stretches between two consecutive spin-ups). Upload it as CSV or JSON,
         *     encoded as UTF-8 (a byte-order mark is accepted). A file whose name ends in `.json` is read as
         *     JSON, one ending in `.csv`, `.tsv`, `.tab` or `.txt` as CSV; otherwise a file whose first
         *     visible character is `{` or `[` is JSON and anything else CSV. Without an explicit name a log
         *     is named after its file (without the extension), a JSON log after its `name` first.
         *
         *     CSV
         *     ---
         *     The first non-blank line is a header naming the columns; column names are case-insensitive
         *     and surrounding whitespace is ignored. Every data row has exactly as many fields as the header.
         *
         *     - Separator: `,`, `;` or tab, detected from the header line (tab, then `;`, then `,`).
         *     - Decimal mark: `.`; with the `;` separator a decimal comma (`0,42`) is accepted as well
         *       (either mark, cell by cell; no thousands separators).
         *     - Fields may be enclosed in double quotes. Numbers are plain decimals (`0.42`, `4.2e-1`);
         *       NaN and infinite values are rejected.
         *     - Line endings LF, CRLF or CR; blank lines (also at the end) are skipped; line numbers in
         *       error messages count every physical line, the header being line 1 unless blank lines
         *       precede it.
         *
         *     Columns (exactly one time column and one rate column, no other columns):
         *
         *     | column         | content                                                                  |
         *     |----------------|--------------------------------------------------------------------------|
         *     | `t_days`       | time in days (any origin, e.g. days since the interval's start)          |
         *     | `t_s`          | time in seconds (any origin)                                             |
         *     | `date`         | calendar date: ISO 8601 date or date-time (`1986-10-01`,                 |
         *     |                | `1986-10-01T06:30:00Z`, `1986-10-01 06:30+03:00`) or `dd.mm.yyyy` as in  |
         *     |                | the paper (`1.10.1986`, optionally followed by a space or `T` and an ISO |
         *     |                | time `HH:MM[:SS]`); dates without a UTC offset are taken as UTC          |
         *     | `omega1_deg_s` | ω₁ in deg/s                                                              |
         *     | `omega1_rad_s` | ω₁ in rad/s                                                              |
         *     | `interval`     | optional: a label naming the interval of the row (any text of up to 100  |
         *     |                | characters without control characters; surrounding spaces are dropped)   |
         *
         *     Rows are in time order within each interval. With an `interval` column the rows of one
         *     interval must be
         *     contiguous (a label that reappears after another interval is an error, because regrouping
         *     would silently reorder the file); intervals keep the order of their first row.
         *
         *     Without an `interval` column the log is split automatically into free-motion intervals. The
         *     sample after a boundary starts a new interval; a boundary lies between two consecutive rows
         *
         *     - at a spin-up: |ω₁| (the magnitude, so that either spin direction works) rises by more
         *       than the spin-up threshold, by default
         *       3·√2·0.005 deg/s ≈ 0.0212 deg/s (3.70e-4 rad/s) — three standard deviations of the
         *       difference of two measurements with the accuracy of 0.005 deg/s quoted in the paper, while
         *       inside a free-motion interval ω₁ only decays; or
         *     - at a gap: the rows are more than the maximum gap apart, by default 7 days — the paper's
         *       complex was re-spun about every 7–10 days, so a week without measurements probably hides a
         *       spin-up; the longest silence inside one of the paper's intervals is 6 days.
         *
         *     Both are parameters of the upload; an `interval` column switches both rules off. Automatic
         *     intervals are labelled `1`, `2`, ... The splitting comes first and the checks apply to each
         *     interval, so one day may end an interval and start the next (as 7.10.1986 does in the paper),
         *     and `t_days` may restart at each spin-up. Inside an interval times must be strictly
         *     increasing: a repeated or earlier time is an error.
         *
         *     Times inside an interval are counted from its first sample. For `t_days` and `t_s` that
         *     sample's own value is kept as the interval's start offset; for `date` the first date is the
         *     interval's `t0` and the offset counts from the log's first date. Example (the paper's first
         *     two intervals, split at the spin-up on 7.10.1986):
         *
         *         date;omega1_deg_s
         *         1.10.1986;0,420
         *         2.10.1986;0,350
         *         4.10.1986;0,242
         *         5.10.1986;0,226
         *         7.10.1986;0,148
         *         7.10.1986;0,440
         *         9.10.1986;0,340
         *
         *     JSON
         *     ----
         *         {"name": "Salyut-7 / Kosmos-1686",
         *          "intervals": [{"label": "1", "t0": "1986-10-01",
         *                         "t_days": [0, 1, 3, 4, 6],
         *                         "omega1_deg_s": [0.420, 0.350, 0.242, 0.226, 0.148]}]}
         *
         *     - `name` (optional string of at most 200 characters): the log's name; an upload's explicit
         *       name overrides it. Without either, the log is named after the file.
         *     - `intervals` (non-empty list), each with `t_days` (days since `t0`, strictly increasing) and
         *       `omega1_deg_s` (as many values), both lists of finite numbers; `label` (optional string of
         *       up to 100 characters, distinct across intervals; absent or null means the position `1`,
         *       `2`, ...) and `t0` (optional: an ISO 8601 or `dd.mm.yyyy` date or date-time, or null).
         *     - No other keys are accepted, and no key may appear twice.
         *     - An interval's times are counted from its first sample: when `t_days[0]` is not 0 the
         *       interval's `t0` becomes `t0 + t_days[0]` and `t_days[0]` is kept as its start offset.
         *
         *     Limits and errors
         *     -----------------
         *     A log has at most `max_points` points (default 2,000,000) and `max_intervals` intervals
         *     (default 10,000); the service may set lower limits. Beyond them the upload is rejected with
         *     `LimitExceeded`, whose `limit` member names the limit (`max_points` or `max_intervals`).
         *
         *     Everything else that does not follow the format is a `ParseError` (HTTP 422) whose detail says
         *     what is wrong and whose members say where: `line` (1-based line of a CSV file, or of invalid
         *     JSON), `column` (CSV header name, or the character column of invalid JSON), `field` (path of a
         *     JSON value, e.g. `intervals[2].t_days[5]`; `$` is the document) and `expected` (what would have
         *     been accepted). Rejected: a file that is not UTF-8; an empty file, a header without rows or a
         *     JSON interval without points; a missing, unknown, duplicated or unnamed column; a rate or time
         *     column in an unknown unit (e.g. `omega1_rpm`); two time or two rate columns; rows with more or
         *     fewer fields than the header; a value that is not a number or date; NaN or infinity; a value
         *     that overflows on conversion to SI units; an empty, overlong or non-contiguous interval label
         *     or one with control characters; a repeated or decreasing time inside an interval (also two
         *     times that differ by less than double precision can resolve); invalid JSON, unknown or
         *     repeated JSON keys, values of the wrong JSON type, unequal lengths of `t_days` and
         *     `omega1_deg_s`, repeated interval labels. Either the whole log is returned or nothing is.
         *
         *     Inside the service everything is SI: times in seconds, rates in rad/s.
         */
        post: operations["upload_dataset_api_v1_datasets_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/datasets/{dataset_id}": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /**
         * Get Dataset
         * @description One dataset with the points of every interval.
         */
        get: operations["get_dataset_api_v1_datasets__dataset_id__get"];
        put?: never;
        post?: never;
        /**
         * Delete Dataset
         * @description Delete a dataset with its intervals and fits.
         */
        delete: operations["delete_dataset_api_v1_datasets__dataset_id__delete"];
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/datasets/{dataset_id}/fits": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /**
         * List Fits
         * @description The fits of a dataset, oldest first.
         */
        get: operations["list_fits_api_v1_datasets__dataset_id__fits_get"];
        put?: never;
        /**
         * Create Fit
         * @description Fit Ω(t)=Ω₀·exp(−(t−t₀)/τ) (4.2) to every interval of a dataset and store the fit.
         */
        post: operations["create_fit_api_v1_datasets__dataset_id__fits_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/datasets/{dataset_id}/fits/{fit_id}": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /**
         * Get Fit
         * @description One stored fit.
         */
        get: operations["get_fit_api_v1_datasets__dataset_id__fits__fit_id__get"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/datasets/{dataset_id}/fits/{fit_id}/figures": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /**
         * Get Fit Figures
         * @description Plotly figures of a stored fit: decay curves with the domain band, and residuals.
         */
        get: operations["get_fit_figures_api_v1_datasets__dataset_id__fits__fit_id__figures_get"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/datasets/{dataset_id}/fits/{fit_id}/report.html": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /**
         * Fit Report
         * @description A self-contained HTML report of a stored fit (opens with no network access).
         */
        get: operations["fit_report_api_v1_datasets__dataset_id__fits__fit_id__report_html_get"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/datasets/{dataset_id}/original": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /**
         * Get Original
         * @description The uploaded file, byte for byte.
         */
        get: operations["get_original_api_v1_datasets__dataset_id__original_get"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/datasets/examples/salyut7": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Create Salyut7 Example
         * @description Store the six free-motion intervals of Salyut-7–Kosmos-1686 (1986) from the paper.
         */
        post: operations["create_salyut7_example_api_v1_datasets_examples_salyut7_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/fits/spin-decay": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Fit Spin Decay
         * @description Stateless spin-decay fit of intervals given in the JSON upload shape; nothing is stored.
         */
        post: operations["fit_spin_decay_api_v1_fits_spin_decay_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/jobs": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /**
         * List Jobs
         * @description Jobs, newest first, without their results.
         */
        get: operations["list_jobs_api_v1_jobs_get"];
        put?: never;
        /**
         * Submit Job
         * @description Queue a job (design map, satellite simulation, Monte Carlo study or refit).
         */
        post: operations["submit_job_api_v1_jobs_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/jobs/{job_id}": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /**
         * Get Job
         * @description A job's status, progress, time-left estimate and, once it succeeded, its result.
         */
        get: operations["get_job_api_v1_jobs__job_id__get"];
        put?: never;
        post?: never;
        /**
         * Cancel Job
         * @description Cancel a job: at once when queued, within about a second when running.
         */
        delete: operations["cancel_job_api_v1_jobs__job_id__delete"];
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/jobs/{job_id}/resubmit": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Resubmit Job
         * @description Queue a new job with the kind and parameters of a finished (or failed) one.
         */
        post: operations["resubmit_job_api_v1_jobs__job_id__resubmit_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/jobs/kinds": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /**
         * List Job Kinds
         * @description The job kinds and the JSON Schema of their parameters.
         */
        get: operations["list_job_kinds_api_v1_jobs_kinds_get"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/replay": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Replay Result
         * @description Recompute a result from the replay JSON embedded in its report.
         */
        post: operations["replay_result_api_v1_replay_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/tokens": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /**
         * List Tokens
         * @description Every token, revoked ones included, oldest first (never the token itself).
         */
        get: operations["list_tokens_api_v1_tokens_get"];
        put?: never;
        /**
         * Create Token
         * @description Create a token. The answer is the only place the token appears: store it now.
         */
        post: operations["create_token_api_v1_tokens_post"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/tokens/{token_id}": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        post?: never;
        /**
         * Revoke Token
         * @description Revoke a token: from now on it is refused with 401. Revoking twice is harmless.
         */
        delete: operations["revoke_token_api_v1_tokens__token_id__delete"];
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/healthz": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /**
         * Healthz
         * @description The process is up.
         */
        get: operations["healthz_healthz_get"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/readyz": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /**
         * Readyz
         * @description The database answers and, when one is configured, the Dask scheduler is reachable.
         */
        get: operations["readyz_readyz_get"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
}
export type webhooks = Record<string, never>;
export interface components {
    schemas: {
        /** Body_upload_dataset_api_v1_datasets_post */
        Body_upload_dataset_api_v1_datasets_post: {
            /**
             * File
             * Format: binary
             * @description The log file: CSV or JSON
             */
            file: string;
            /**
             * Max Gap Days
             * @description A gap longer than this starts a new interval
             */
            max_gap_days?: number | null;
            /** Name */
            name?: string | null;
            /**
             * Spinup Threshold Deg S
             * @description ω₁ rise between consecutive samples that marks a spin-up
             */
            spinup_threshold_deg_s?: number | null;
        };
        /** DatasetDetail */
        DatasetDetail: {
            /**
             * Created At
             * Format: date-time
             */
            created_at: string;
            /** Filename */
            filename: string | null;
            /** Format */
            format: string;
            /** Id */
            id: string;
            /** Intervals */
            intervals: components["schemas"]["IntervalWithPoints"][];
            /** N Points */
            n_points: number;
            /** Name */
            name: string;
            /**
             * Sha256
             * @description sha256 of the uploaded bytes, hex
             */
            sha256: string;
        };
        /** DatasetList */
        DatasetList: {
            /** Items */
            items: components["schemas"]["DatasetOut"][];
            /** Total */
            total: number;
        };
        /** DatasetOut */
        DatasetOut: {
            /**
             * Created At
             * Format: date-time
             */
            created_at: string;
            /** Filename */
            filename: string | null;
            /** Format */
            format: string;
            /** Id */
            id: string;
            /** Intervals */
            intervals: components["schemas"]["IntervalOut"][];
            /** N Points */
            n_points: number;
            /** Name */
            name: string;
            /**
             * Sha256
             * @description sha256 of the uploaded bytes, hex
             */
            sha256: string;
        };
        /** DomainOut */
        DomainOut: {
            /** Limited By Max */
            limited_by_max: string;
            /** Limited By Min */
            limited_by_min: string;
            /** Omega Max Deg S */
            omega_max_deg_s: number;
            /** Omega Min Deg S */
            omega_min_deg_s: number;
        };
        /** FigureSet */
        FigureSet: {
            /** Figures */
            figures: {
                [key: string]: {
                    [key: string]: unknown;
                };
            };
        };
        /** FitList */
        FitList: {
            /** Items */
            items: components["schemas"]["FitOut"][];
        };
        /**
         * FitOptions
         * @description Options of a spin-decay fit; every field is optional.
         */
        FitOptions: {
            /**
             * Lambda
             * @description λ = A/C of the satellite, for the applicability domain
             * @default 0.056
             */
            lambda: number;
            /**
             * Omega0 Deg S
             * @description Orbital rate ω₀, for the applicability domain
             * @default 0.067
             */
            omega0_deg_s: number;
            /**
             * Sigma Deg S
             * @description Per-point measurement sigma for a weighted fit (the paper quotes about 0.005 deg/s); null: unweighted least squares as in the paper
             */
            sigma_deg_s?: number | null;
            /**
             * Threshold Deg S
             * @description Rate below which a re-spin is due; null: the domain's lower bound
             */
            threshold_deg_s?: number | null;
        };
        /** FitOut */
        FitOut: {
            /**
             * Created At
             * Format: date-time
             */
            created_at: string;
            /** Dataset Id */
            dataset_id: string;
            domain: components["schemas"]["DomainOut"];
            /** Figures */
            figures?: {
                [key: string]: {
                    [key: string]: unknown;
                };
            } | null;
            /** Id */
            id: string;
            /** Intervals */
            intervals: components["schemas"]["IntervalFitOut"][];
            /** Options */
            options: {
                [key: string]: unknown;
            };
            /** Spinlab Version */
            spinlab_version: string;
            summary: components["schemas"]["FitSummaryOut"];
        };
        /** FitResultOut */
        FitResultOut: {
            domain: components["schemas"]["DomainOut"];
            /** Figures */
            figures?: {
                [key: string]: {
                    [key: string]: unknown;
                };
            } | null;
            /** Intervals */
            intervals: components["schemas"]["IntervalFitOut"][];
            /** Options */
            options: {
                [key: string]: unknown;
            };
            summary: components["schemas"]["FitSummaryOut"];
        };
        /** FitSummaryOut */
        FitSummaryOut: {
            /** Chi2 */
            chi2: number | null;
            /** Dof */
            dof: number | null;
            /** N Intervals */
            n_intervals: number;
            /** P Value */
            p_value: number | null;
            /** Paper Tau Mean Days */
            paper_tau_mean_days?: number | null;
            /** Paper Tau Std Days */
            paper_tau_std_days?: number | null;
            /** Tau Mean Days */
            tau_mean_days: number | null;
            /** Tau Std Days */
            tau_std_days: number | null;
            /** Tau Weighted Days */
            tau_weighted_days: number | null;
            /** Tau Weighted Stderr Days */
            tau_weighted_stderr_days: number | null;
            /** Warnings */
            warnings: string[];
        };
        /** IntervalFitOut */
        IntervalFitOut: {
            /** Chi2 Reduced */
            chi2_reduced: number | null;
            /** Ci Method */
            ci_method: string;
            /** Fitted Deg S */
            fitted_deg_s: number[];
            /** Label */
            label: string;
            /** Message */
            message: string;
            /** N Points */
            n_points: number;
            /** Omega0 Deg S */
            omega0_deg_s: number | null;
            /** Omega0 Stderr Deg S */
            omega0_stderr_deg_s: number | null;
            /** Omega1 Deg S */
            omega1_deg_s: number[];
            /** Outside Domain */
            outside_domain: boolean[];
            /** Paper Sigma Deg S */
            paper_sigma_deg_s?: number | null;
            /**
             * Paper Tau Days
             * @description Published τ (built-in example only)
             */
            paper_tau_days?: number | null;
            /** Residuals Deg S */
            residuals_deg_s: number[];
            /** Respin After Days */
            respin_after_days: number | null;
            /** Respin Date */
            respin_date: string | null;
            /**
             * Sigma Deg S
             * @description √(L/N), the paper's quality measure
             */
            sigma_deg_s: number | null;
            /** Success */
            success: boolean;
            /** T Days */
            t_days: number[];
            /** T0 */
            t0: string | null;
            /**
             * Tau Ci95 Days
             * @description [lo, hi]; null where the profile is open
             */
            tau_ci95_days: (number | null)[];
            /** Tau Days */
            tau_days: number | null;
            /** Tau Stderr Days */
            tau_stderr_days: number | null;
            /** Warnings */
            warnings: string[];
        };
        /** IntervalIn */
        IntervalIn: {
            /** Label */
            label: string;
            /** Omega1 Deg S */
            omega1_deg_s: number[];
            /** T Days */
            t_days: number[];
            /**
             * T0
             * @description ISO 8601 date of the first sample, or null
             */
            t0?: string | null;
        };
        /** IntervalOut */
        IntervalOut: {
            /** Label */
            label: string;
            /** N Points */
            n_points: number;
            /**
             * Start Offset Days
             * @description Log time of the interval's first sample (auto-split logs)
             * @default 0
             */
            start_offset_days: number;
            /**
             * T0
             * @description Date of the interval's first sample, if known
             */
            t0: string | null;
        };
        /** IntervalPoints */
        IntervalPoints: {
            /** Omega1 Deg S */
            omega1_deg_s: number[];
            /**
             * T Days
             * @description Days since the interval's first sample
             */
            t_days: number[];
        };
        /** IntervalWithPoints */
        IntervalWithPoints: {
            /** Label */
            label: string;
            /** N Points */
            n_points: number;
            points: components["schemas"]["IntervalPoints"];
            /**
             * Start Offset Days
             * @description Log time of the interval's first sample (auto-split logs)
             * @default 0
             */
            start_offset_days: number;
            /**
             * T0
             * @description Date of the interval's first sample, if known
             */
            t0: string | null;
        };
        /**
         * JobAccepted
         * @description The queued job; poll ``GET /api/v1/jobs/{id}`` for its progress.
         */
        JobAccepted: {
            /** Id */
            id: string;
            /**
             * Kind
             * @enum {string}
             */
            kind: "design-map" | "satellite-simulation" | "monte-carlo" | "refit";
            /**
             * Status
             * @enum {string}
             */
            status: "queued" | "running" | "succeeded" | "failed" | "cancelled";
        };
        /**
         * JobCreate
         * @description A job to queue: its kind and the kind's parameters (``GET /jobs/kinds`` lists them).
         */
        JobCreate: {
            /**
             * Kind
             * @enum {string}
             */
            kind: "design-map" | "satellite-simulation" | "monte-carlo" | "refit";
            /** Params */
            params?: {
                [key: string]: unknown;
            };
        };
        /** JobKindList */
        JobKindList: {
            /** Items */
            items: components["schemas"]["JobKindOut"][];
        };
        /** JobKindOut */
        JobKindOut: {
            /**
             * Kind
             * @enum {string}
             */
            kind: "design-map" | "satellite-simulation" | "monte-carlo" | "refit";
            /**
             * Params Schema
             * @description JSON Schema of the kind's params
             */
            params_schema: {
                [key: string]: unknown;
            };
            /** Summary */
            summary: string;
        };
        /** JobList */
        JobList: {
            /**
             * Items
             * @description Newest first, without results
             */
            items: components["schemas"]["JobOut"][];
            /** Total */
            total: number;
        };
        /**
         * JobOut
         * @description A job's state. ``result`` is set once it succeeded; ``error`` says why it failed.
         */
        JobOut: {
            /**
             * Attempts
             * @description Times a runner started the job (> 1 after a recovery)
             */
            attempts: number;
            /** Cancel Requested */
            cancel_requested: boolean;
            /**
             * Created At
             * Format: date-time
             */
            created_at: string;
            /** Error */
            error: string | null;
            /**
             * Eta S
             * @description Estimated seconds left (running jobs, from the current attempt's rate)
             */
            eta_s: number | null;
            /** Finished At */
            finished_at: string | null;
            /** Id */
            id: string;
            /**
             * Kind
             * @enum {string}
             */
            kind: "design-map" | "satellite-simulation" | "monte-carlo" | "refit";
            /**
             * Params
             * @description The parameters as validated and stored
             */
            params: {
                [key: string]: unknown;
            };
            progress: components["schemas"]["JobProgress"];
            /**
             * Result
             * @description The kind's result; null unless succeeded (or omitted with ?result=false)
             */
            result: {
                [key: string]: unknown;
            } | null;
            /** Started At */
            started_at: string | null;
            /**
             * Status
             * @enum {string}
             */
            status: "queued" | "running" | "succeeded" | "failed" | "cancelled";
        };
        /** JobProgress */
        JobProgress: {
            /**
             * Done
             * @description Chunks finished
             */
            done: number;
            /**
             * Total
             * @description Chunks in the job
             */
            total: number;
        };
        /**
         * Problem
         * @description An RFC 9457 problem detail, with Spinlab's extension members.
         */
        Problem: {
            /**
             * Column
             * @default null
             */
            column: string | null;
            /** Detail */
            detail: string;
            /**
             * Field
             * @default null
             */
            field: string | null;
            /**
             * Limit
             * @default null
             */
            limit: string | null;
            /**
             * Line
             * @default null
             */
            line: number | null;
            /** Status */
            status: number;
            /** Title */
            title: string;
            /** Type */
            type: string;
        } & {
            [key: string]: unknown;
        };
        /**
         * ReplayRequest
         * @description The JSON embedded in a report (``<script id="spinlab-replay">``), as it is.
         */
        ReplayRequest: {
            /** Inputs */
            inputs: {
                [key: string]: unknown;
            };
            /**
             * Kind
             * @description Result kind, e.g. 'spin-decay-fit'
             */
            kind: string;
        } & {
            [key: string]: unknown;
        };
        /** ReplayResult */
        ReplayResult: {
            /** Kind */
            kind: string;
            /** Result */
            result: {
                [key: string]: unknown;
            };
        };
        /**
         * Role
         * @description Roles in increasing order of power; each includes the rights of those before it.
         * @enum {string}
         */
        Role: "viewer" | "analyst" | "admin";
        /**
         * StatelessFitRequest
         * @description The JSON upload shape plus the fit options.
         */
        StatelessFitRequest: {
            /** Intervals */
            intervals: components["schemas"]["IntervalIn"][];
            /**
             * Lambda
             * @description λ = A/C of the satellite, for the applicability domain
             * @default 0.056
             */
            lambda: number;
            /**
             * Name
             * @default request
             */
            name: string;
            /**
             * Omega0 Deg S
             * @description Orbital rate ω₀, for the applicability domain
             * @default 0.067
             */
            omega0_deg_s: number;
            /**
             * Sigma Deg S
             * @description Per-point measurement sigma for a weighted fit (the paper quotes about 0.005 deg/s); null: unweighted least squares as in the paper
             */
            sigma_deg_s?: number | null;
            /**
             * Threshold Deg S
             * @description Rate below which a re-spin is due; null: the domain's lower bound
             */
            threshold_deg_s?: number | null;
        };
        /** TokenCreate */
        TokenCreate: {
            /**
             * Name
             * @description Who or what uses the token; recorded as created_by of its work
             */
            name: string;
            /** @description viewer (read), analyst (upload, fit, simulate), admin */
            role: components["schemas"]["Role"];
        };
        /** TokenCreated */
        TokenCreated: {
            /** Active */
            active: boolean;
            /**
             * Created At
             * Format: date-time
             */
            created_at: string;
            /** Id */
            id: string;
            /**
             * Last Used At
             * @description Last use, to the minute
             */
            last_used_at: string | null;
            /** Name */
            name: string;
            /** Revoked At */
            revoked_at: string | null;
            role: components["schemas"]["Role"];
            /**
             * Token
             * @description The bearer token. Shown only in this answer: only its sha256 is stored
             */
            token: string;
        };
        /** TokenList */
        TokenList: {
            /** Items */
            items: components["schemas"]["TokenOut"][];
        };
        /** TokenOut */
        TokenOut: {
            /** Active */
            active: boolean;
            /**
             * Created At
             * Format: date-time
             */
            created_at: string;
            /** Id */
            id: string;
            /**
             * Last Used At
             * @description Last use, to the minute
             */
            last_used_at: string | null;
            /** Name */
            name: string;
            /** Revoked At */
            revoked_at: string | null;
            role: components["schemas"]["Role"];
        };
    };
    responses: never;
    parameters: never;
    requestBodies: never;
    headers: never;
    pathItems: never;
}
export type $defs = Record<string, never>;
export interface operations {
    list_datasets_api_v1_datasets_get: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["DatasetList"];
                };
            };
            /** @description Missing, unknown or revoked API token */
            401: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description The token's role may not do this */
            403: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    upload_dataset_api_v1_datasets_post: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                "multipart/form-data": components["schemas"]["Body_upload_dataset_api_v1_datasets_post"];
            };
        };
        responses: {
            /** @description Successful Response */
            201: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["DatasetOut"];
                };
            };
            /** @description The request body cannot be read as its declared content type */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Missing, unknown or revoked API token */
            401: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description The token's role may not do this */
            403: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description The request body is over its size limit (the limit is named) */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Invalid input (problem+json naming the field, line, column or limit) */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    get_dataset_api_v1_datasets__dataset_id__get: {
        parameters: {
            query?: never;
            header?: never;
            path: {
                dataset_id: string;
            };
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["DatasetDetail"];
                };
            };
            /** @description Missing, unknown or revoked API token */
            401: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description The token's role may not do this */
            403: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description No such object */
            404: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Invalid input (problem+json naming the field, line, column or limit) */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    delete_dataset_api_v1_datasets__dataset_id__delete: {
        parameters: {
            query?: never;
            header?: never;
            path: {
                dataset_id: string;
            };
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description Successful Response */
            204: {
                headers: {
                    [name: string]: unknown;
                };
                content?: never;
            };
            /** @description Missing, unknown or revoked API token */
            401: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description The token's role may not do this */
            403: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description No such object */
            404: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Invalid input (problem+json naming the field, line, column or limit) */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    list_fits_api_v1_datasets__dataset_id__fits_get: {
        parameters: {
            query?: never;
            header?: never;
            path: {
                dataset_id: string;
            };
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["FitList"];
                };
            };
            /** @description Missing, unknown or revoked API token */
            401: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description The token's role may not do this */
            403: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description No such object */
            404: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Invalid input (problem+json naming the field, line, column or limit) */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    create_fit_api_v1_datasets__dataset_id__fits_post: {
        parameters: {
            query?: {
                /** @description Include plotly figure JSON */
                figures?: boolean;
            };
            header?: never;
            path: {
                dataset_id: string;
            };
            cookie?: never;
        };
        requestBody?: {
            content: {
                "application/json": components["schemas"]["FitOptions"] | null;
            };
        };
        responses: {
            /** @description Successful Response */
            201: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["FitOut"];
                };
            };
            /** @description The request body cannot be read as its declared content type */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Missing, unknown or revoked API token */
            401: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description The token's role may not do this */
            403: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description No such object */
            404: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description The request body is over its size limit (the limit is named) */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Invalid input (problem+json naming the field, line, column or limit) */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    get_fit_api_v1_datasets__dataset_id__fits__fit_id__get: {
        parameters: {
            query?: {
                /** @description Include plotly figure JSON */
                figures?: boolean;
            };
            header?: never;
            path: {
                dataset_id: string;
                fit_id: string;
            };
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["FitOut"];
                };
            };
            /** @description Missing, unknown or revoked API token */
            401: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description The token's role may not do this */
            403: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description No such object */
            404: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Invalid input (problem+json naming the field, line, column or limit) */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    get_fit_figures_api_v1_datasets__dataset_id__fits__fit_id__figures_get: {
        parameters: {
            query?: never;
            header?: never;
            path: {
                dataset_id: string;
                fit_id: string;
            };
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["FigureSet"];
                };
            };
            /** @description Missing, unknown or revoked API token */
            401: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description The token's role may not do this */
            403: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description No such object */
            404: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Invalid input (problem+json naming the field, line, column or limit) */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    fit_report_api_v1_datasets__dataset_id__fits__fit_id__report_html_get: {
        parameters: {
            query?: {
                /** @description Send as an attachment */
                download?: boolean;
            };
            header?: never;
            path: {
                dataset_id: string;
                fit_id: string;
            };
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "text/html": string;
                };
            };
            /** @description Missing, unknown or revoked API token */
            401: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description The token's role may not do this */
            403: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description No such object */
            404: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Invalid input (problem+json naming the field, line, column or limit) */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    get_original_api_v1_datasets__dataset_id__original_get: {
        parameters: {
            query?: never;
            header?: never;
            path: {
                dataset_id: string;
            };
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content?: never;
            };
            /** @description Missing, unknown or revoked API token */
            401: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description The token's role may not do this */
            403: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description No such object */
            404: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Invalid input (problem+json naming the field, line, column or limit) */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    create_salyut7_example_api_v1_datasets_examples_salyut7_post: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description Successful Response */
            201: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["DatasetOut"];
                };
            };
            /** @description Missing, unknown or revoked API token */
            401: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description The token's role may not do this */
            403: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    fit_spin_decay_api_v1_fits_spin_decay_post: {
        parameters: {
            query?: {
                /** @description Include plotly figure JSON */
                figures?: boolean;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                "application/json": components["schemas"]["StatelessFitRequest"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["FitResultOut"];
                };
            };
            /** @description The request body cannot be read as its declared content type */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Missing, unknown or revoked API token */
            401: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description The token's role may not do this */
            403: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description The request body is over its size limit (the limit is named) */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Invalid input (problem+json naming the field, line, column or limit) */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    list_jobs_api_v1_jobs_get: {
        parameters: {
            query?: {
                kind?: ("design-map" | "satellite-simulation" | "monte-carlo" | "refit") | null;
                limit?: number;
                offset?: number;
                status?: ("queued" | "running" | "succeeded" | "failed" | "cancelled") | null;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["JobList"];
                };
            };
            /** @description Missing, unknown or revoked API token */
            401: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description The token's role may not do this */
            403: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Invalid input (problem+json naming the field, line, column or limit) */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    submit_job_api_v1_jobs_post: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                "application/json": components["schemas"]["JobCreate"];
            };
        };
        responses: {
            /** @description Successful Response */
            202: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["JobAccepted"];
                };
            };
            /** @description The request body cannot be read as its declared content type */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Missing, unknown or revoked API token */
            401: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description The token's role may not do this */
            403: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description The request body is over its size limit (the limit is named) */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Invalid input (problem+json naming the field, line or limit) */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    get_job_api_v1_jobs__job_id__get: {
        parameters: {
            query?: {
                /** @description Include the result (false while polling) */
                result?: boolean;
            };
            header?: never;
            path: {
                job_id: string;
            };
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["JobOut"];
                };
            };
            /** @description Missing, unknown or revoked API token */
            401: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description The token's role may not do this */
            403: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description No such object */
            404: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Invalid input (problem+json naming the field, line, column or limit) */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    cancel_job_api_v1_jobs__job_id__delete: {
        parameters: {
            query?: never;
            header?: never;
            path: {
                job_id: string;
            };
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description Successful Response */
            202: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["JobOut"];
                };
            };
            /** @description Missing, unknown or revoked API token */
            401: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description The token's role may not do this */
            403: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description No such object */
            404: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Invalid input (problem+json naming the field, line, column or limit) */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    resubmit_job_api_v1_jobs__job_id__resubmit_post: {
        parameters: {
            query?: never;
            header?: never;
            path: {
                job_id: string;
            };
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description Successful Response */
            202: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["JobAccepted"];
                };
            };
            /** @description Missing, unknown or revoked API token */
            401: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description The token's role may not do this */
            403: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description No such object */
            404: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Invalid input (problem+json naming the field, line or limit) */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    list_job_kinds_api_v1_jobs_kinds_get: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["JobKindList"];
                };
            };
            /** @description Missing, unknown or revoked API token */
            401: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description The token's role may not do this */
            403: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    replay_result_api_v1_replay_post: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                "application/json": components["schemas"]["ReplayRequest"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["ReplayResult"];
                };
            };
            /** @description The request body cannot be read as its declared content type */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Missing, unknown or revoked API token */
            401: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description The token's role may not do this */
            403: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description The request body is over its size limit (the limit is named) */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Invalid input (problem+json naming the field, line, column or limit) */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    list_tokens_api_v1_tokens_get: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["TokenList"];
                };
            };
            /** @description Missing, unknown or revoked API token */
            401: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description The token's role may not do this */
            403: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    create_token_api_v1_tokens_post: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                "application/json": components["schemas"]["TokenCreate"];
            };
        };
        responses: {
            /** @description Successful Response */
            201: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["TokenCreated"];
                };
            };
            /** @description The request body cannot be read as its declared content type */
            400: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Missing, unknown or revoked API token */
            401: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description The token's role may not do this */
            403: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description The request body is over its size limit (the limit is named) */
            413: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Invalid input (problem+json naming the field, line, column or limit) */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    revoke_token_api_v1_tokens__token_id__delete: {
        parameters: {
            query?: never;
            header?: never;
            path: {
                token_id: string;
            };
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["TokenOut"];
                };
            };
            /** @description Missing, unknown or revoked API token */
            401: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description The token's role may not do this */
            403: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description No such object */
            404: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Invalid input (problem+json naming the field, line, column or limit) */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    healthz_healthz_get: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": {
                        [key: string]: string;
                    };
                };
            };
        };
    };
    readyz_readyz_get: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody?: never;
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": unknown;
                };
            };
        };
    };
}
