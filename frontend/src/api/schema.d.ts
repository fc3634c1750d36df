/**
 * Types of the Spinlab HTTP API, generated from frontend/openapi.json by openapi-typescript.
 * Do not edit: run `npm run gen:api` after the backend schema changes.
 */

export interface paths {
    "/api/v1/analyses": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /**
         * List Analyses
         * @description Stored analyses and succeeded jobs, newest first, without their results, each with
         *     the links to read it, its report and its view in the dashboard.
         */
        get: operations["list_analyses"];
        put?: never;
        /**
         * Create Analysis
         * @description Compute ``inputs`` as the kind's synchronous route does (same bounds, same deadline,
         *     the same 422 naming the job kind past them) and store inputs and result.
         */
        post: operations["create_analysis"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/analyses/{analysis_id}": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /**
         * Get Analysis
         * @description One stored analysis; with ``figures=true`` its figures, built from its inputs.
         */
        get: operations["get_analysis"];
        put?: never;
        post?: never;
        /**
         * Delete Analysis
         * @description Delete a stored analysis.
         */
        delete: operations["delete_analysis"];
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/analyses/{analysis_id}/report.html": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /**
         * Get Analysis Report
         * @description The self-contained HTML report of a stored analysis, from its inputs.
         */
        get: operations["get_analysis_report"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/coaxial/approximation-errors": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Approximation Errors
         * @description Where the closed forms hold: their errors against the full equations along |G| or μ.
         *
         *     One full integration of (2.14)–(2.15) per value of the family's parameter; each closed
         *     form's relative error, the law error ≈ floor + C·x^p fitted to it, and the exponent the
         *     theory predicts. At most 64 values, and a bound on their summed nutation periods.
         */
        post: operations["approximation_errors"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/coaxial/approximation-errors/report.html": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Coaxial Approximation Errors Report
         * @description A self-contained HTML report of an approximation-error scan (its route's body).
         */
        post: operations["approximation_errors_report"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/coaxial/curves": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Curves
         * @description θ(t) of chosen design points (Fig. 4): full equations with the approximations.
         */
        post: operations["coaxial_curves"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/coaxial/design-map": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Design Map
         * @description The Fig. 3 map over {Δ_A, Δ_C} (at most 64 × 64 cells), line (4.10), ranked candidates.
         */
        post: operations["compute_design_map"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/coaxial/design-map/report.html": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Coaxial Design Map Report
         * @description A self-contained HTML report of a design map (the body of /coaxial/design-map).
         */
        post: operations["design_map_report"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/coaxial/preset": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /**
         * Preset
         * @description The §4 example of the coaxial paper and seven illustrative candidate points.
         */
        get: operations["get_coaxial_preset"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/coaxial/simulate": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Simulate
         * @description Full equations (2.14)–(2.15) of one design point beside the approximations (3.10), (4.4).
         */
        post: operations["simulate_coaxial"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/coaxial/simulate/report.html": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Coaxial Simulation Report
         * @description A self-contained HTML report of a coaxial simulation (the body of /coaxial/simulate).
         */
        post: operations["coaxial_simulation_report"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/datasets": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /**
         * List Datasets
         * @description List stored datasets, newest first; ``total`` counts them all.
         */
        get: operations["list_datasets"];
        put?: never;
        /**
         * Upload a measurement log
         * @description Upload a measurement log of ω₁ (CSV or JSON; formats in the API description).
         *
         *     The original bytes are stored with their sha256. A rejected file stores nothing and gets a
         *     problem+json answer naming the line, column or field: 422 for content, 413 over the size limit.
         *     The form fields (`name`, the numbers) and the file name are UTF-8 text; a field in another
         *     encoding is refused (422 naming the field) rather than stored garbled. A `name` is at most 200
         *     characters without control characters (line breaks included).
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
         *     - `name` (optional string of at most 200 characters without control characters): the log's
         *       name; an upload's explicit name overrides it. Without either, the log is named after the file.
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
         *     that overflows on conversion to SI units or back to the unit the API shows it in (an
         *     `omega1_rad_s` of 1e308 has no finite value in deg/s); an empty, overlong or non-contiguous
         *     interval label, or a label or name with a control character (line feed, carriage return and
         *     tab included) or a Unicode line separator; a repeated or decreasing time inside an interval
         *     (also two times that differ by less than double precision can resolve); invalid JSON, unknown or
         *     repeated JSON keys, values of the wrong JSON type, unequal lengths of `t_days` and
         *     `omega1_deg_s`, repeated interval labels. Either the whole log is returned or nothing is.
         *
         *     Inside the service everything is SI: times in seconds, rates in rad/s.
         */
        post: operations["upload_dataset"];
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
        get: operations["get_dataset"];
        put?: never;
        post?: never;
        /**
         * Delete Dataset
         * @description Delete a dataset with its intervals and fits.
         */
        delete: operations["delete_dataset"];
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
        get: operations["list_fits"];
        put?: never;
        /**
         * Create Fit
         * @description Fit Ω(t)=Ω₀·exp(−(t−t₀)/τ) (4.2) to every interval of a dataset and store the fit.
         */
        post: operations["create_fit"];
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
        get: operations["get_fit"];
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
        get: operations["get_fit_figures"];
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
         * @description A self-contained HTML report of a stored fit (opens with no network access); with
         *     ``respin=true`` it includes the re-spin schedule and the forecast of |Ω| from the fit.
         */
        get: operations["get_fit_report"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/datasets/{dataset_id}/measurements": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Append measurements
         * @description Append measurements to a dataset: the request body is rows in an upload format.
         *
         *     `Content-Type: text/csv` (or `text/tab-separated-values`, `text/plain`) is read as CSV,
         *     `application/json` as a JSON log; anything else is told apart by its content as an upload is.
         *     The columns, units, validation and errors are those of `POST /api/v1/datasets`: a rejected
         *     body stores nothing and gets a problem+json answer naming the `line`, `column` or `field`.
         *
         *     The rows must be later than the dataset's last sample (422 naming the first row that is not)
         *     and on its time base: `date` rows for a dataset whose samples have dates, `t_days`/`t_s` rows
         *     (the log time of the upload) for one without. They extend the dataset's last free-motion
         *     interval unless the dataset's own split rules (the upload's `spinup_threshold_deg_s` and
         *     `max_gap_days`, or their defaults) put a boundary between its last sample and the first new
         *     row, or inside the new rows: a spin-up (|ω₁| rising by more than the threshold) or a gap
         *     longer than the maximum starts a new interval, labelled by its position. Stored intervals
         *     never change, except that the last one may be extended.
         *
         *     Each append is one transaction and one revision (with its bytes and sha256, see
         *     `…/revisions`); appends to one dataset are serialised, each placed after the one before. With
         *     an `Idempotency-Key` header a retry answers the first append's result without adding rows;
         *     the same key with another body is refused (422). A watched dataset is refitted and its
         *     forecast updated before the answer (`GET …/watch`), unless its current interval holds
         *     `watch_refit_job_min_points` points or more (a setting, 50 000 by default): then the refit is
         *     a `watch-refit` job named by `refit_job_id`, and the forecast is stored when it finishes.
         */
        post: operations["append_measurements"];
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
        get: operations["get_dataset_original"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/datasets/{dataset_id}/revisions": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /**
         * List Revisions
         * @description Every revision of a dataset, oldest first: 1 is the upload, each append adds one.
         */
        get: operations["list_revisions"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/datasets/{dataset_id}/revisions/{revision}/original": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /**
         * Get Revision Original
         * @description The bytes of one revision as they were sent (the upload for revision 1).
         */
        get: operations["get_revision_original"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/datasets/{dataset_id}/watch": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /**
         * Get Watch
         * @description The watch of a dataset: its options, the latest forecast and every refit before it.
         */
        get: operations["get_watch"];
        /**
         * Put Watch
         * @description Watch a dataset: refit its current interval after every append and forecast when |Ω|
         *     reaches the re-spin threshold (null: the applicability domain's lower bound).
         *
         *     The first refit is done before the answer, or, for a current interval of
         *     `watch_refit_job_min_points` points or more, queued as a `watch-refit` job (`latest` then
         *     stays as it was until the job finishes).
         */
        put: operations["put_watch"];
        post?: never;
        /**
         * Delete Watch
         * @description Stop watching a dataset (its forecast history is kept with the dataset).
         */
        delete: operations["delete_watch"];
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
        post: operations["create_salyut7_example"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/events": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /**
         * Server-sent events
         * @description A stream of `text/event-stream` events, for any token (viewers included).
         *
         *     The token goes in the `Authorization: Bearer` header, or, for a browser's `EventSource` (which
         *     cannot send headers), in the `access_token` query parameter: this route alone accepts it there.
         *
         *     Each event has an `id` (increasing), an `event` kind and JSON `data`:
         *
         *     - `append`: `{dataset_id, revision, n_points_added, n_points, extended_interval, new_intervals}`;
         *     - `refit`: a watched dataset's current interval refitted, `{dataset_id, revision,
         *       interval_label, tau_days, omega1_deg_s, respin_due_at}`;
         *     - `respin-due-soon`: the same, when a refit first puts the re-spin within 48 h;
         *     - `job-finished`: `{job_id, status}`.
         *
         *     An event is written in the transaction of the change it reports and gets its `id` only once
         *     that transaction has committed, after every event already in the stream: a change that is
         *     rolled back sends nothing, and a client that has seen id N misses no event by asking for the
         *     ids above N. Events are stored with what they report, so a client that reconnects with the
         *     `Last-Event-ID` header (browsers' `EventSource` sends it by itself) or `?last_event_id=` gets
         *     every event after that id, also across a restart of the server; without either the stream
         *     starts with the next event.
         */
        get: operations["events"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/fits/compare": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Compare Fits
         * @description Two or more stored fits side by side: τ with its 95 % interval per interval (matched by
         *     label), and every fit's difference from the first with the uncertainty of the difference.
         */
        post: operations["compare_fits"];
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
        post: operations["fit_spin_decay"];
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
        get: operations["list_jobs"];
        put?: never;
        /**
         * Submit Job
         * @description Queue a job (design map, satellite simulation, Monte Carlo study or refit).
         *
         *     At most ``max_active_jobs_per_token`` jobs of one token and ``max_active_jobs`` in all are
         *     queued or running at once: beyond, 429 (the token's) or 503 (the service's), with
         *     ``Retry-After``. One design map has at most ``max_job_cells`` cells (422).
         */
        post: operations["submit_job"];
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
        get: operations["get_job"];
        put?: never;
        post?: never;
        /**
         * Cancel Job
         * @description Cancel a job: at once when queued, within about a second when running.
         */
        delete: operations["cancel_job"];
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/jobs/{job_id}/figures": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /**
         * Get Job Figures
         * @description Plotly figures of a succeeded job (409 until it has succeeded).
         */
        get: operations["get_job_figures"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/jobs/{job_id}/report.html": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /**
         * Job Report
         * @description A self-contained HTML report of a succeeded job (409 until it has succeeded).
         */
        get: operations["get_job_report"];
        put?: never;
        post?: never;
        delete?: never;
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
        post: operations["resubmit_job"];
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
        get: operations["list_job_kinds"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/orientation/applicability": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Applicability
         * @description Domain of the exponential decay law (4.1): above the largest resonance, cos²β₀ ≥ cos2_min.
         */
        post: operations["applicability"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/orientation/decay-law": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Decay Law
         * @description Ω(t) under the averaged evolution (2.8)/(2.9) of a fluid or flywheel damper.
         */
        post: operations["decay_law"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/orientation/decay-law/report.html": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Orientation Decay Law Report
         * @description A self-contained HTML report of an averaged decay law (the body of /decay-law).
         */
        post: operations["decay_law_report"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/orientation/identify": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Identify Damper
         * @description The one damper parameter left free (fluid: (R₂₂ + R₃₃)/A; flywheel: J/A, κ₁ or κ₂)
         *     that reproduces a fitted τ through the averaged law (2.8)/(2.9), with the interval
         *     propagated from τ's.
         *
         *     From a stored fit the value is refined against fits of (4.2) to the law at the fit's own
         *     times (a flywheel's weak-friction κ₁ can take seconds; the synchronous budget applies);
         *     from a given τ the closed form (3.1)/(3.3) averaged over the measured rates is inverted.
         */
        post: operations["identify_damper"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/orientation/precession": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Precession
         * @description The conical precession (2.3) at a spin rate Ω: β₀, P₀ and whether it exists.
         */
        post: operations["precession"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/orientation/preset": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /**
         * Get Preset
         * @description The paper's λ and ω₀ with a flywheel damper that gives the measured τ ≈ 8.5 days.
         */
        get: operations["get_orientation_preset"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/orientation/required-moments": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Required Moments
         * @description How large an external moment would have to be, alone, to give an observed τ (§4).
         *
         *     The linear moment −kω₁ (the form of the eddy-current moment) gives (4.1) with k/A = 1/τ;
         *     a constant moment brakes linearly, and the one that removes the same spin over the
         *     interval is M_c/A = −Ω₀(1 − e^(−T/τ))/T. With A given, both are also in N·m·s and N·m,
         *     to set beside the moments §4 estimates.
         */
        post: operations["required_moments"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/orientation/required-moments/report.html": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Orientation Required Moments Report
         * @description A self-contained HTML report of the required external moments (§4's check).
         */
        post: operations["required_moments_report"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/orientation/resonances": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Resonances
         * @description Resonant spin rates Ω, conditions (2.7), or (2.6) with orbital harmonics (m_max).
         */
        post: operations["resonances"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/orientation/simulate": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Simulate
         * @description Full equations (1.1)–(1.2) with the flywheel damper against the averaged law.
         */
        post: operations["simulate_orientation"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/orientation/simulate/report.html": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Orientation Simulation Report
         * @description A self-contained HTML report of a full orientation simulation (the body of /simulate).
         */
        post: operations["orientation_simulation_report"];
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/planning/respin": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        get?: never;
        put?: never;
        /**
         * Plan Respin
         * @description Spin-up dates that keep |Ω| of (4.2) inside the domain of (4.1) with a confidence.
         *
         *     τ comes from a stored fit (its intervals' mean and spread, or one interval) or is given;
         *     the schedule, the number of spin-ups, the total Δω and the probability of leaving the
         *     domain between two spin-ups are evaluated by Monte Carlo over τ. The work (samples ×
         *     (free intervals + forecast times)) is bounded: past the limit the answer is 422 naming it.
         */
        post: operations["plan_respin"];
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
        post: operations["replay"];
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
        get: operations["list_tokens"];
        put?: never;
        /**
         * Create Token
         * @description Create a token. The answer is the only place the token appears: store it now.
         */
        post: operations["create_token"];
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
        delete: operations["revoke_token"];
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/watches": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /**
         * List Watches
         * @description Every watched dataset: its latest forecast, the re-spin status now and its τ trend.
         */
        get: operations["list_watches"];
        put?: never;
        post?: never;
        delete?: never;
        options?: never;
        head?: never;
        patch?: never;
        trace?: never;
    };
    "/api/v1/whoami": {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        /**
         * Whoami
         * @description The name and role of the request's token (any role).
         */
        get: operations["whoami"];
        put?: never;
        post?: never;
        delete?: never;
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
        get: operations["healthz"];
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
         * @description The database answers, the workers have started and, if configured, Dask is reachable.
         */
        get: operations["readyz"];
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
        /**
         * AcrossResonanceOut
         * @description The full equations beside (2.8) across resonances (§2, after (2.8)), per revolution.
         */
        AcrossResonanceOut: {
            /**
             * Averaged Mean Deg S
             * @description Mean Ω of (2.8) over the same revolutions (null after a stop)
             */
            averaged_mean_deg_s: (number | null)[];
            /**
             * Full Mean Deg S
             * @description Mean ω₁ of the full equations
             */
            full_mean_deg_s: (number | null)[];
            /**
             * Max Deviation After
             * @description max |deviation| after it (null without a passage)
             */
            max_deviation_after: number | null;
            /**
             * Max Deviation Before
             * @description max |deviation| before the first passage
             */
            max_deviation_before: number | null;
            /**
             * Relative Deviation
             * @description full / averaged − 1
             */
            relative_deviation: (number | null)[];
            /**
             * Revolution Mid Days
             * @description Mid-times of the revolutions, days
             */
            revolution_mid_days: number[];
            /**
             * Segments
             * @description One per stretch between passages
             */
            segments: components["schemas"]["DeviationSegmentOut"][];
        };
        /**
         * AnalysisCreate
         * @description A computation to run and store: its kind and the body of its synchronous route.
         *
         *     ``inputs`` is the body of ``POST /orientation/simulate`` (orientation-simulation),
         *     ``/orientation/decay-law`` (decay-law), ``/coaxial/simulate`` (coaxial-simulation) or
         *     ``/coaxial/design-map`` (design-map), with the same bounds.
         */
        AnalysisCreate: {
            /** Inputs */
            inputs?: {
                [key: string]: unknown;
            };
            /**
             * Kind
             * @enum {string}
             */
            kind: "orientation-simulation" | "decay-law" | "coaxial-simulation" | "design-map";
            /**
             * Name
             * @description What the analyst calls it
             */
            name: string;
        };
        /** AnalysisList */
        AnalysisList: {
            /**
             * Items
             * @description Newest first, without results
             */
            items: components["schemas"]["AnalysisListItem"][];
            /** Total */
            total: number;
        };
        /**
         * AnalysisListItem
         * @description A stored analysis, or a succeeded job (kind ``job:<job kind>``, with ``job_id``).
         */
        AnalysisListItem: {
            /**
             * Created At
             * Format: date-time
             * @description When the result was stored (a job: finished)
             */
            created_at: string;
            /**
             * Created By
             * @description Name of the token that stored or submitted it
             */
            created_by: string | null;
            /** Id */
            id: string;
            /**
             * Job Id
             * @description The job's id, for a job entry
             */
            job_id?: string | null;
            /** Kind */
            kind: ("orientation-simulation" | "decay-law" | "coaxial-simulation" | "design-map") | ("job:design-map" | "job:satellite-simulation" | "job:monte-carlo" | "job:refit");
            links: components["schemas"]["EntryLinks"];
            /** Name */
            name: string;
            /**
             * Spinlab Version
             * @description None for a job
             */
            spinlab_version: string | null;
        };
        /** AnalysisOut */
        AnalysisOut: {
            /**
             * Created At
             * Format: date-time
             */
            created_at: string;
            /**
             * Created By
             * @description Name of the token that stored it
             */
            created_by: string | null;
            /** Figures */
            figures?: {
                [key: string]: {
                    [key: string]: unknown;
                };
            } | null;
            /** Id */
            id: string;
            /**
             * Inputs
             * @description The inputs as validated (defaults filled in)
             */
            inputs: {
                [key: string]: unknown;
            };
            /**
             * Kind
             * @enum {string}
             */
            kind: "orientation-simulation" | "decay-law" | "coaxial-simulation" | "design-map";
            /** Name */
            name: string;
            /**
             * Result
             * @description The answer of the kind's synchronous route
             */
            result: {
                [key: string]: unknown;
            };
            /** Spinlab Version */
            spinlab_version: string;
        };
        /** AppendOut */
        AppendOut: {
            /** Dataset Id */
            dataset_id: string;
            /**
             * Extended Interval
             * @description Label of the interval the first rows extended; null when they started a new interval (a spin-up or a long gap at the junction)
             */
            extended_interval: string | null;
            /** Format */
            format: string;
            /** Intervals */
            intervals: components["schemas"]["IntervalOut"][];
            /**
             * N Points
             * @description Points of the dataset after the append
             */
            n_points: number;
            /** N Points Added */
            n_points_added: number;
            /**
             * New Intervals
             * @description Labels of the intervals the rows started
             */
            new_intervals: string[];
            /**
             * Refit Job Id
             * @description A watched dataset whose current interval holds watch_refit_job_min_points points or more is refitted by this watch-refit job (GET /api/v1/jobs/{id}), which stores the forecast when it finishes; null when the refit was done before the answer, the dataset is not watched, or the answer is a replay
             */
            refit_job_id?: string | null;
            /**
             * Revision
             * @description The revision this append created
             */
            revision: number;
            /**
             * Sha256
             * @description sha256 of the appended bytes, hex
             */
            sha256: string;
        };
        /**
         * ApplicabilityOut
         * @description The band of |Ω| where the exponential decay law (4.1) applies.
         */
        ApplicabilityOut: {
            /** Cos2 Min */
            cos2_min: number;
            /**
             * Existence Limit Deg S
             * @description Bound ω₀(4 − 3λ)/λ of the precession (2.3)
             */
            existence_limit_deg_s: number;
            /**
             * Figures
             * @description With ?figures=true: beta0 (β₀(Ω) with resonances and the band)
             */
            figures?: {
                [key: string]: {
                    [key: string]: unknown;
                };
            } | null;
            /**
             * Is Empty
             * @description No Ω satisfies both conditions (e.g. λ ≳ 0.17)
             */
            is_empty: boolean;
            limited_by: components["schemas"]["LimitedBy"];
            /**
             * Omega Max Deg S
             * @description Upper bound: where cos²β₀(Ω) falls to cos2_min
             */
            omega_max_deg_s: number;
            /** Omega Max Over Omega0 */
            omega_max_over_omega0: number;
            /**
             * Omega Min Deg S
             * @description Lower bound: the largest resonance of (2.7)
             */
            omega_min_deg_s: number;
            /** Omega Min Over Omega0 */
            omega_min_over_omega0: number;
            /**
             * P0 At Min Deg S
             * @description P₀ at the lower bound (the paper's '1.96ω₀')
             */
            p0_at_min_deg_s: number;
            /**
             * Resonances
             * @description All resonances of (2.7), l = 1..l_max
             */
            resonances: components["schemas"]["ResonanceOut"][];
            /**
             * Warnings
             * @description What the band means for the answer, e.g. that it is empty (is_empty)
             * @default []
             */
            warnings: string[];
        };
        /** ApplicabilityRequest */
        ApplicabilityRequest: {
            /**
             * Cos2 Min
             * @description Threshold on cos²β₀(Ω); the paper uses 0.99
             * @default 0.99
             */
            cos2_min: number;
            /**
             * L Max
             * @description Highest harmonic of (2.7) searched (1..200)
             * @default 8
             */
            l_max: number;
            /**
             * Lambda
             * @description λ = A/C, axial over equatorial moment of inertia (the theory needs 0 < λ < 1)
             */
            lambda: number;
            /**
             * Omega0 Deg S
             * @description Orbital rate ω₀, deg/s (0.067 for the paper's 90-minute orbit)
             */
            omega0_deg_s: number;
        };
        /**
         * ApproximationErrorScanOut
         * @description Errors of every closed form against the full equations along the family.
         */
        ApproximationErrorScanOut: {
            /** Closed Forms */
            closed_forms: components["schemas"]["ClosedFormErrorsOut"][];
            /** Figures */
            figures?: {
                [key: string]: {
                    [key: string]: unknown;
                };
            } | null;
            /**
             * Inputs
             * @description The request as validated (defaults filled in)
             */
            inputs: {
                [key: string]: unknown;
            };
            /**
             * Mean Theta2 Bound
             * @description Bound on the relative error of (4.5) from averaging over a finite burn, per value (the floor under its G² law)
             */
            mean_theta2_bound: (number | null)[];
            /** Message */
            message: string;
            /**
             * Parameter
             * @enum {string}
             */
            parameter: "g" | "mu";
            /**
             * Parameter Label
             * @description The parameter with its symbol
             */
            parameter_label: string;
            /**
             * Success
             * @description Whether every full integration reached T
             */
            success: boolean;
            /**
             * Values
             * @description The parameter's values, ascending
             */
            values: number[];
            /** Warnings */
            warnings?: string[];
        };
        /**
         * ApproximationErrorsOut
         * @description Largest deviations of the closed forms from the full equations over [0, T].
         *
         *     A member is null where the approximation itself is not finite (far outside its
         *     assumptions, e.g. an inertia change that makes a closed form overflow).
         */
        ApproximationErrorsOut: {
            /**
             * Averaged Gamma Rad
             * @description γ of the averaged solution (4.4)
             */
            averaged_gamma_rad: number | null;
            /**
             * Averaged Psi Rad
             * @description ψ of (4.4)
             */
            averaged_psi_rad: number | null;
            /**
             * Averaged Theta Rad
             * @description √(γ² + ψ²) of (4.4) against the exact θ
             */
            averaged_theta_rad: number | null;
            /**
             * Exact Phase Rate Rad S
             * @description (p₂, q₂) of (3.2) with the exact phase (3.4)
             */
            exact_phase_rate_rad_s: number | null;
            /**
             * Final Theta Averaged Rad
             * @description θ(T) of (4.4)
             */
            final_theta_averaged_rad: number | null;
            /**
             * Fresnel Gamma Rad
             * @description γ of the Fresnel solution (3.10)
             */
            fresnel_gamma_rad: number | null;
            /**
             * Fresnel Psi Rad
             * @description ψ of (3.10)
             */
            fresnel_psi_rad: number | null;
            /**
             * Fresnel Theta Rad
             * @description √(γ² + ψ²) of (3.10) against the exact θ
             */
            fresnel_theta_rad: number | null;
            /**
             * Max Theta Averaged Rad
             * @description max θ of (4.4)
             */
            max_theta_averaged_rad: number | null;
            /**
             * Mean Theta2 Averaged Rel
             * @description Relative error of ⟨θ²⟩ of (4.5)
             */
            mean_theta2_averaged_rel: number | null;
            /**
             * Small Angle Theta Rad
             * @description √(γ² + ψ²) (3.8) against the exact θ
             */
            small_angle_theta_rad: number | null;
            /**
             * Transverse Rate Drift Rad S
             * @description Drift of √(p₂² + q₂²) of the full solution (conserved under (2.15))
             */
            transverse_rate_drift_rad_s: number | null;
            /**
             * Truncated Rate Rad S
             * @description (p₂, q₂) of the truncated rates (3.6)
             */
            truncated_rate_rad_s: number | null;
        };
        /**
         * ApproximationErrorsRequest
         * @description A family of design points through ``base`` along one small parameter of the theory.
         *
         *     ``parameter = "g"`` sets G(0) = sign(G_base)·value and scales γ₀, ψ₀ with it (angles
         *     O(ε), as (3.7)–(3.8) assume); run it on a base without a burn (Δ_A = Δ_C = 0) or on the
         *     line (4.10) to see the G-errors alone. ``parameter = "mu"`` sets Δ_A = value·A and scales
         *     Δ_C with Δ_A (the design direction is kept); run it at a small G (``base.g0`` = −0.005,
         *     say) to see the μ-errors alone. One full integration per value.
         */
        ApproximationErrorsRequest: {
            /** @description The case the family runs through */
            base?: components["schemas"]["CoaxialInputs"];
            /**
             * N Samples
             * @description Samples of each full run over [0, T], on which the largest errors are taken
             * @default 1001
             */
            n_samples: number;
            /**
             * Parameter
             * @description g: the amplitude |G| of (3.2); mu: μ = Δ_A/A of (4.2)
             * @default g
             * @enum {string}
             */
            parameter: "g" | "mu";
            /**
             * Values
             * @description 2 to 64 distinct values of the parameter in (0, 1) (dimensionless); default: G 0.01–0.32 or μ 0.025–0.2, doubling
             */
            values?: number[] | null;
        };
        /**
         * AveragedEvolutionOut
         * @description (2.8) integrated between and through the resonances of (2.7) (§2, after (2.8)).
         */
        AveragedEvolutionOut: {
            /** @description A singular point the solution tends to without reaching it */
            approach: components["schemas"]["SingularPointOut"] | null;
            /**
             * Intervals Deg S
             * @description Intervals of |Ω| between consecutive resonant points, deg/s: inside each (2.8) holds with error O(ε) over times ~1/ε
             */
            intervals_deg_s: [
                number,
                number
            ][];
            /**
             * Passages
             * @description Regular resonances crossed
             */
            passages: components["schemas"]["ResonancePassageOut"][];
            /**
             * Resonances
             * @description Every resonance of (2.7), Ω_r > 0
             */
            resonances: components["schemas"]["ResonanceOut"][];
            /** @description A singular point reached: the end */
            stop: components["schemas"]["SingularPointOut"] | null;
        };
        /** Body_upload_dataset */
        Body_upload_dataset: {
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
        /**
         * CandidateIn
         * @description A labelled design point {Δ_A, Δ_C}.
         */
        CandidateIn: {
            /**
             * Delta A
             * @description Δ_A, kg·m² (|Δ_A| < A₁)
             */
            delta_a: number;
            /**
             * Delta C
             * @description Δ_C, kg·m² (|Δ_C| < C₁)
             */
            delta_c: number;
            /**
             * Label
             * @description Unique label of the point
             */
            label: string;
        };
        /**
         * CentreOfMassIn
         * @description Mass and centre-of-mass offset during the burn: the term m(t)ρ_C²(t) of (2.12).
         *
         *     The origin is the initial centre of mass (ρ_C(0) = 0); mass and offset along the common
         *     axis change linearly over the burn, as the inertias do (3.1): m(t) = m₀ + (m_f − m₀)t/T,
         *     ρ_C(t) = ρ_Cf·t/T. The full equations then integrate (2.12) with the reduced equatorial
         *     inertia A₃(t) − m(t)ρ_C²(t); ρ_Cf = 0 gives (2.15) exactly. The closed forms (3.10),
         *     (4.4), (4.5) do not have the term.
         */
        CentreOfMassIn: {
            /**
             * Mass Final Kg
             * @description m_f, mass at burn-out, kg
             */
            mass_final_kg: number;
            /**
             * Mass Initial Kg
             * @description m₀, mass of the system at ignition, kg
             */
            mass_initial_kg: number;
            /**
             * Rho C Final M
             * @description ρ_Cf = ρ_C(T), offset of the centre of mass along the axis at burn-out, m (either sign; only ρ_C² enters (2.12)). A₃(t) − m(t)ρ_C²(t) must stay positive.
             */
            rho_c_final_m: number;
        };
        /**
         * ClosedFormErrorsOut
         * @description The relative errors of one closed form along the family, and its scaling laws.
         */
        ClosedFormErrorsOut: {
            /**
             * At Solver Accuracy
             * @description Every error is below 1e-7: the closed form is exact along this family, and what is left is the integrator's error (no law to read from it)
             */
            at_solver_accuracy: boolean;
            /**
             * Error Of
             * @description What the error measures and relative to what
             */
            error_of: string;
            /**
             * Fitted Law
             * @description The law to compare with the theory (floored where the theory has a floor)
             */
            fitted_law: ("power" | "floored") | null;
            /** @description floor + C·x^p, the floor free */
            floored_law: components["schemas"]["ScalingLawOut"] | null;
            /**
             * Label
             * @description What it is, with its equation number
             */
            label: string;
            /**
             * Name
             * @description Key of the closed form, e.g. fresnel_angles_3_10
             */
            name: string;
            /** @description Pure power law C·x^p */
            power_law: components["schemas"]["ScalingLawOut"] | null;
            /**
             * Relative Errors
             * @description One per value (null: not finite)
             */
            relative_errors: (number | null)[];
            /**
             * Theory Exponent
             * @description The exponent the theory predicts along this family, if it predicts one
             */
            theory_exponent: number | null;
            /**
             * Theory Reason
             * @description Why the theory predicts that exponent
             */
            theory_reason: string | null;
            /**
             * Theory With Floor
             * @description Whether the predicted law holds only above a floor
             */
            theory_with_floor: boolean;
        };
        /**
         * CoaxialInputs
         * @description Inertias, burn and initial state of two coaxial bodies of variable mass.
         *
         *     Body 1 (a spinning solid-rocket motor) loses inertia linearly over the burn, (3.1):
         *     A₁(t) = A₁ − Δ_A·t/T, C₁(t) = C₁ − Δ_C·t/T; body 2 keeps A₂, C₂. Defaults are the worked
         *     example of §4 of the coaxial paper. Give exactly one of ``transverse_rate_rad_s`` (with
         *     ``transverse_rate_sign``) and ``g0``; giving ``g0`` alone replaces the default transverse
         *     rate.
         *
         *     The paper's example gives "L₀ = 1.1 rad/s". L₀ is defined as the dimensionless amplitude
         *     G(0) of (3.2), but G = 1.1 would break the small-nutation assumption (3.7); the defaults
         *     read it as the initial transverse rate 1.1 rad/s with q₂(0) = +1.1 rad/s
         *     (transverse_rate_sign = 1), i.e. G(0) = 1.1/ω ≈ −0.306 with ω = −C₁σ₀/A = −3.6 rad/s; the
         *     other sign is transverse_rate_sign = -1 (see that field for why the preset uses +1).
         */
        CoaxialInputs: {
            /**
             * A1
             * @description A₁, equatorial inertia of body 1 at t = 0, kg·m² (1e-06 to 1e+09 kg·m²)
             * @default 2.5
             */
            a1: number;
            /**
             * A2
             * @description A₂, equatorial inertia of body 2, kg·m² (1e-06 to 1e+09 kg·m²)
             * @default 2.5
             */
            a2: number;
            /**
             * Burn Time S
             * @description Burn time T, s (0.001 to 100000 s)
             * @default 25
             */
            burn_time_s: number;
            /**
             * C1
             * @description C₁, axial inertia of body 1 at t = 0, kg·m² (1e-06 to 1e+09 kg·m²)
             * @default 0.9
             */
            c1: number;
            /**
             * C2
             * @description C₂, axial inertia of body 2, kg·m² (1e-06 to 1e+09 kg·m²)
             * @default 0.3
             */
            c2: number;
            /** @description Mass and centre-of-mass offset of (2.12); none: (2.15), the paper's equations without the term */
            centre_of_mass?: components["schemas"]["CentreOfMassIn"] | null;
            /**
             * Delta A
             * @description Δ_A = A₁ − A₁(T), the change of A₁ over the burn, kg·m²; |Δ_A| < A₁ (the final inertia stays positive (4.2) and at most doubles)
             * @default 0
             */
            delta_a: number;
            /**
             * Delta C
             * @description Δ_C = C₁ − C₁(T), the change of C₁ over the burn, kg·m²; |Δ_C| < C₁ (the final inertia stays positive (4.2) and at most doubles)
             * @default 0
             */
            delta_c: number;
            /**
             * Delta0 Rad
             * @description δ(0), relative angle of body 1, rad (|angle| ≤ 2π)
             * @default 0
             */
            delta0_rad: number;
            /**
             * G0
             * @description Signed dimensionless amplitude G(0) = L₀ of (3.2), instead of transverse_rate_rad_s (|G(0)| ≤ 10)
             */
            g0?: number | null;
            /**
             * Gamma0 Rad
             * @description γ(0) of (2.14), rad (|γ| < 1.5: (2.14) is singular at |γ| = π/2)
             * @default 0.1
             */
            gamma0_rad: number;
            /**
             * M Delta N M
             * @description Constant internal torque M_δ between the bodies, N·m (0 in the paper; |M_δ| ≤ 1e+06 N·m)
             * @default 0
             */
            m_delta_n_m: number;
            /**
             * Phi0 Rad
             * @description φ(0) of (2.14), rad (|angle| ≤ 2π)
             * @default 0
             */
            phi0_rad: number;
            /**
             * Psi0 Rad
             * @description ψ(0) of (2.14), rad (|angle| ≤ 2π)
             * @default 0.1
             */
            psi0_rad: number;
            /**
             * R0 Rad S
             * @description r₀, initial axial rate of body 2, rad/s (|rate| ≤ 10000 rad/s)
             * @default 0
             */
            r0_rad_s: number;
            /**
             * S0 Rad
             * @description s₀, initial phase F(0) of (3.2), rad (|angle| ≤ 2π)
             * @default 0
             */
            s0_rad: number;
            /**
             * Sigma0 Rad S
             * @description σ₀, initial spin of body 1 relative to body 2, rad/s (|rate| ≤ 10000 rad/s)
             * @default 20
             */
            sigma0_rad_s: number;
            /**
             * Transverse Rate Rad S
             * @description Initial transverse rate √(p₂² + q₂²) of body 2, rad/s, in the direction (p₂, q₂)(0) = ±(sin s₀, cos s₀) that transverse_rate_sign gives (0 to 10000 rad/s).
             * @default 1.1
             */
            transverse_rate_rad_s: number | null;
            /**
             * Transverse Rate Sign
             * @description Sign of the initial transverse rate: 1 gives (p₂(0), q₂(0)) = w·(sin s₀, cos s₀) and G(0) = w/ω, -1 the opposite direction and G(0) = −w/ω (w = transverse_rate_rad_s). Only with transverse_rate_rad_s; g0 carries its own sign. The paper's example gives 'L₀ = 1.1 rad/s'. L₀ is defined as the dimensionless amplitude G(0) of (3.2), but G = 1.1 would break the small-nutation assumption (3.7), and the unit is that of a rate: the preset reads it as the initial transverse rate, 1.1 rad/s. Its sign: the only rate (3.2)–(3.6) build from L₀ is ωL₀, the amplitude of p₂ = ωL₀ sin F, q₂ = ωL₀ cos F; with s₀ = 0 it is q₂(0). The preset takes the printed value with its sign as that rate, q₂(0) = ωL₀ = +1.1 rad/s (p₂(0) = 0), which is the initial state the full equations (2.15) start from; with ω = −C₁σ₀/A = −3.6 rad/s (4.7) this is G(0) = L₀ = 1.1/ω ≈ −0.306. The other sign, q₂(0) = −1.1 rad/s (G(0) ≈ +0.306), is what reading 1.1 rad/s as |ω|L₀ with L₀ > 0 gives, i.e. §3's convention 'ω > 0 for definiteness' carried into an example whose ω is negative; the text does not say. The sign decides whether the term 2L₀D/(1 + τ̄) of (4.5) (D = ψ₀ cos s₀ − γ₀ sin s₀ = 0.1 rad here) takes from ⟨θ²⟩ or adds to it: on the line Δ_A = Δ_C = 0 the full equations give ⟨θ²⟩ = 0.1356 rad² with the preset's sign and 0.2528 rad² with the other (transverse_rate_sign = -1).
             * @default 1
             * @enum {integer}
             */
            transverse_rate_sign: 1 | -1;
        };
        /** ComparedFitOut */
        ComparedFitOut: {
            /**
             * Created At
             * Format: date-time
             */
            created_at: string;
            /** Dataset Id */
            dataset_id: string;
            /** Dataset Name */
            dataset_name: string;
            /** Fit Id */
            fit_id: string;
            /** N Intervals */
            n_intervals: number;
            /**
             * Options Text
             * @description The fit's options in one line (method, λ, ω₀, excluded)
             */
            options_text: string;
            /** Tau Mean Days */
            tau_mean_days: number | null;
            /** Tau Std Days */
            tau_std_days: number | null;
            /** Tau Weighted Days */
            tau_weighted_days: number | null;
            /** Tau Weighted Stderr Days */
            tau_weighted_stderr_days: number | null;
        };
        /**
         * CurveOut
         * @description θ(t) of one design point: full equations and the approximations (Fig. 4).
         */
        CurveOut: {
            /**
             * Criterion
             * @description Δ_A/A − Δ_C/C₁ of (4.9)
             */
            criterion: number;
            /**
             * Delta A
             * @description kg·m²
             */
            delta_a: number;
            /**
             * Delta C
             * @description kg·m²
             */
            delta_c: number;
            /** Label */
            label: string;
            /**
             * Rank
             * @description Rank among the map's candidates, if given
             */
            rank: number | null;
            /**
             * Reference
             * @description True for the constant-inertia curve
             */
            reference: boolean;
            /**
             * Region
             * @description D above the line Δ_A = k·Δ_C (4.10), where condition (4.8) holds and the nutation decreases; N below it; L on the line, within a relative tolerance: |Δ_A/A − Δ_C/C₁| ≤ 1e-09·max(|Δ_A/A|, |Δ_C/C₁|) (rounding noise cannot decide between D and N there)
             * @enum {string}
             */
            region: "D" | "N" | "L";
            /** Success */
            success: boolean;
            /** T S */
            t_s: number[];
            /**
             * Theta Approx Rad
             * @description √(γ² + ψ²) of the Fresnel solution (3.10)
             */
            theta_approx_rad: number[];
            /**
             * Theta Averaged Rad
             * @description √(γ² + ψ²) of (4.4)
             */
            theta_averaged_rad: number[];
            /**
             * Theta Rad
             * @description Exact θ, full equations
             */
            theta_rad: (number | null)[];
            /**
             * Theta Small Angle Rad
             * @description √(γ² + ψ²) (3.8), full
             */
            theta_small_angle_rad: (number | null)[];
        };
        /**
         * CurvePointIn
         * @description A design point whose θ(t) is wanted; ``rank`` keeps a map candidate's number and colour.
         */
        CurvePointIn: {
            /**
             * Delta A
             * @description Δ_A, kg·m² (|Δ_A| < A₁)
             */
            delta_a: number;
            /**
             * Delta C
             * @description Δ_C, kg·m² (|Δ_C| < C₁)
             */
            delta_c: number;
            /**
             * Label
             * @description Unique label of the point
             */
            label: string;
            /**
             * Rank
             * @description Rank of the point among the map's candidates, if it is one
             */
            rank?: number | null;
        };
        /** CurvesOut */
        CurvesOut: {
            /** Curves */
            curves: components["schemas"]["CurveOut"][];
            /** Figures */
            figures?: {
                [key: string]: {
                    [key: string]: unknown;
                };
            } | null;
            /** Inputs */
            inputs: {
                [key: string]: unknown;
            };
        };
        /**
         * CurvesRequest
         * @description θ(t) of chosen design points (Fig. 4): full equations and approximations.
         */
        CurvesRequest: {
            base?: components["schemas"]["CoaxialInputs"];
            /** Candidates */
            candidates: components["schemas"]["CurvePointIn"][];
            /**
             * Include Reference
             * @description Add the constant-inertia curve (Δ_A = Δ_C = 0), the reference of Fig. 4
             * @default true
             */
            include_reference: boolean;
            /**
             * N Samples
             * @description Samples of each curve over [0, T]
             * @default 501
             */
            n_samples: number;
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
             * Revision
             * @description The revision shown: 1 is the upload, each append adds one
             * @default 1
             */
            revision: number;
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
             * Revision
             * @description The revision shown: 1 is the upload, each append adds one
             * @default 1
             */
            revision: number;
            /**
             * Sha256
             * @description sha256 of the uploaded bytes, hex
             */
            sha256: string;
        };
        /**
         * DecayLawOut
         * @description Ω(t) under an averaged law, with its local decay time −Ω/Ω̇.
         */
        DecayLawOut: {
            applicability: components["schemas"]["ApplicabilityOut"];
            /**
             * Damper Type
             * @enum {string}
             */
            damper_type: "flywheel" | "fluid";
            /** @description When the exact average starts below the largest resonance or reaches it: the evolution between and through the resonances (null: the run stays above them) */
            evolution?: components["schemas"]["AveragedEvolutionOut"] | null;
            /** Figures */
            figures?: {
                [key: string]: {
                    [key: string]: unknown;
                };
            } | null;
            fluid: components["schemas"]["FluidCoefficientsOut"] | null;
            flywheel: components["schemas"]["FlywheelCoefficientsOut"] | null;
            /**
             * Law
             * @enum {string}
             */
            law: "exact-average" | "closed-form";
            /** Message */
            message: string;
            /** Omega Deg S */
            omega_deg_s: number[];
            /** Success */
            success: boolean;
            /**
             * Synchronous Limit Days
             * @description Time for the exact average to reach the largest resonance (null: never)
             */
            synchronous_limit_days: number | null;
            /** T Days */
            t_days: number[];
            /**
             * Tau Days Local
             * @description −Ω/Ω̇ under the same law, days (null where Ω̇ = 0)
             */
            tau_days_local: (number | null)[];
            /**
             * Warnings
             * @description Where the answer's assumptions do not hold: an empty applicability domain (the law then describes no exponential decay), Ω outside the domain
             * @default []
             */
            warnings: string[];
        };
        /** DecayLawRequest */
        DecayLawRequest: {
            /** Damper */
            damper: components["schemas"]["FlywheelDamperIn"] | components["schemas"]["FluidDamperIn"];
            /**
             * Duration Days
             * @description Length of the run, days (at most 36525 days); at most the synchronous limit (the time the averaged law takes to bring |Ω| down to the largest resonance)
             */
            duration_days: number;
            /** @description An external moment about Ox₁ beside the damper, the ⟨m₁⟩ of (2.9) (none in the paper's examples); the closed form keeps it for the fluid damper only */
            external_moment?: components["schemas"]["ExternalMomentIn"] | null;
            /**
             * Lambda
             * @description λ = A/C, axial over equatorial moment of inertia (the theory needs 0 < λ < 1)
             */
            lambda: number;
            /**
             * Law
             * @description "exact-average": Ω̇ = εQ₁(Ω) of (2.8)/(2.9) with cos²β₀ kept; "closed-form": (3.1) for the fluid damper, (3.4) for the flywheel (cos²β₀ ≈ 1)
             * @default exact-average
             * @enum {string}
             */
            law: "exact-average" | "closed-form";
            /**
             * N Points
             * @description Samples of Ω(t), uniform in t
             * @default 201
             */
            n_points: number;
            /**
             * Omega Initial Deg S
             * @description Ω at t = 0, deg/s; the conical precession (2.3) must exist there and |Ω| must lie above the largest resonance of (2.7)
             */
            omega_initial_deg_s: number;
            /**
             * Omega0 Deg S
             * @description Orbital rate ω₀, deg/s (0.067 for the paper's 90-minute orbit)
             */
            omega0_deg_s: number;
        };
        /**
         * DesignMapJobResult
         * @description A design-map job: the answer of ``POST /coaxial/design-map``, without curves.
         */
        DesignMapJobResult: {
            /**
             * Candidates
             * @description Sorted by rank
             */
            candidates: components["schemas"]["RankedCandidateOut"][];
            constant_inertia: components["schemas"]["ReferenceOut"];
            /**
             * Curves
             * @description θ(t) of the candidates named in curve_labels
             * @default null
             */
            curves: components["schemas"]["CurveOut"][] | null;
            /**
             * Figures
             * @default null
             */
            figures: {
                [key: string]: {
                    [key: string]: unknown;
                };
            } | null;
            grid: components["schemas"]["GridOut"];
            /**
             * Inputs
             * @description The request as validated (defaults filled in)
             */
            inputs: {
                [key: string]: unknown;
            };
            /**
             * K
             * @description Slope A/C₁ of the line (4.10)
             */
            k: number;
            /**
             * @description discriminator enum property added by openapi-typescript
             * @enum {string}
             */
            kind: "design-map";
            line: components["schemas"]["LineOut"];
            /** Message */
            message: string;
            /**
             * Metric
             * @enum {string}
             */
            metric: "mean_theta2" | "final_theta" | "max_theta";
            /** Metric Unit */
            metric_unit: string;
            /** N Failed Cells */
            n_failed_cells: number;
            /**
             * Success
             * @description Whether every cell's integration reached T
             */
            success: boolean;
        };
        /** DesignMapOut */
        DesignMapOut: {
            /**
             * Candidates
             * @description Sorted by rank
             */
            candidates: components["schemas"]["RankedCandidateOut"][];
            constant_inertia: components["schemas"]["ReferenceOut"];
            /**
             * Curves
             * @description θ(t) of the candidates named in curve_labels
             */
            curves?: components["schemas"]["CurveOut"][] | null;
            /** Figures */
            figures?: {
                [key: string]: {
                    [key: string]: unknown;
                };
            } | null;
            grid: components["schemas"]["GridOut"];
            /**
             * Inputs
             * @description The request as validated (defaults filled in)
             */
            inputs: {
                [key: string]: unknown;
            };
            /**
             * K
             * @description Slope A/C₁ of the line (4.10)
             */
            k: number;
            line: components["schemas"]["LineOut"];
            /** Message */
            message: string;
            /**
             * Metric
             * @enum {string}
             */
            metric: "mean_theta2" | "final_theta" | "max_theta";
            /** Metric Unit */
            metric_unit: string;
            /** N Failed Cells */
            n_failed_cells: number;
            /**
             * Success
             * @description Whether every cell's integration reached T
             */
            success: boolean;
        };
        /**
         * DesignMapRequest
         * @description The Fig. 3 map over an n_a × n_c grid of {Δ_A, Δ_C}, with ranked candidates.
         *
         *     At most 64 × 64 = 4096 cells are computed synchronously (``limit: max_sync_cells``);
         *     larger grids go to the jobs API, ``POST /api/v1/jobs`` with kind ``design-map`` and this
         *     body (without ``curve_labels``/``curve_samples``) as ``params``.
         */
        DesignMapRequest: {
            /** @description Everything but the design point (its delta_a/delta_c are ignored) */
            base?: components["schemas"]["CoaxialInputs"];
            /**
             * Candidates
             * @description Design points to rank by (4.9)
             */
            candidates?: components["schemas"]["CandidateIn"][];
            /**
             * Curve Labels
             * @description Labels of candidates whose θ(t) curves to include in the answer
             */
            curve_labels?: string[];
            /**
             * Curve Samples
             * @description Samples of each θ(t) curve
             * @default 501
             */
            curve_samples: number;
            /**
             * Delta A Range
             * @description [lo, hi] of Δ_A, kg·m²; −A₁ < lo < hi < A₁ (4.2)
             * @default [
             *       0,
             *       1
             *     ]
             */
            delta_a_range: [
                number,
                number
            ];
            /**
             * Delta C Range
             * @description [lo, hi] of Δ_C, kg·m²; −C₁ < lo < hi < C₁ (4.2)
             * @default [
             *       0,
             *       0.3
             *     ]
             */
            delta_c_range: [
                number,
                number
            ];
            /**
             * Metric
             * @description mean_theta2: (1/T)∫θ² dt over the burn (rad²); final_theta: θ(T) (rad); max_theta: max θ over the burn (rad)
             * @default mean_theta2
             * @enum {string}
             */
            metric: "mean_theta2" | "final_theta" | "max_theta";
            /**
             * N A
             * @description Grid points along Δ_A (ends included, at most 1024)
             * @default 64
             */
            n_a: number;
            /**
             * N C
             * @description Grid points along Δ_C (ends included, at most 1024)
             * @default 64
             */
            n_c: number;
        };
        /**
         * DeviationSegmentOut
         * @description The deviation of the full equations from (2.8) between two consecutive passages.
         */
        DeviationSegmentOut: {
            /**
             * Max Abs Deviation
             * @description max |full mean / (2.8) mean − 1| over them (null without a revolution)
             */
            max_abs_deviation: number | null;
            /**
             * Mean Deviation
             * @description Mean of full mean / (2.8) mean − 1
             */
            mean_deviation: number | null;
            /**
             * N Revolutions
             * @description Complete orbital revolutions inside the stretch
             */
            n_revolutions: number;
            /** @description The resonance passed at t_start_days (null for the first stretch) */
            resonance_at_start: components["schemas"]["ResonanceOut"] | null;
            /**
             * T End Days
             * @description To the next passage or the end, days
             */
            t_end_days: number;
            /**
             * T Start Days
             * @description From the start or a passage, days
             */
            t_start_days: number;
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
        /**
         * EntryLinks
         * @description Where an entry of the list is read, reported and shown.
         */
        EntryLinks: {
            /**
             * Api
             * @description The stored analysis or job, in this API
             */
            api: string;
            /**
             * Dashboard
             * @description The dashboard's address of the view showing it (a hash of `/`), if any
             */
            dashboard: string | null;
            /**
             * Report
             * @description Its self-contained HTML report
             */
            report: string;
        };
        /**
         * ExcludedPoint
         * @description One point left out of the fit (an outlier): the interval's label and the point's index.
         */
        ExcludedPoint: {
            /**
             * Index
             * @description 0-based index of the point in the interval
             */
            index: number;
            /**
             * Interval
             * @description Label of the interval
             */
            interval: string;
        };
        /**
         * ExternalMomentIn
         * @description m₁/A = M_c/A − (k/A)ω₁ about the longitudinal axis: the ⟨m₁⟩ term of (2.9).
         *
         *     §4 names two such moments and rules them out by order of magnitude: the eddy-current
         *     moment of the Earth's magnetic field (the form −kω₁) and the non-potential aerodynamic
         *     moment (about constant over a revolution). Both are given per unit axial moment A, as the
         *     rates they change Ω by. ``POST /api/v1/orientation/required-moments`` says how large
         *     either would have to be, alone, to give an observed τ.
         */
        ExternalMomentIn: {
            /**
             * Constant Deg S Per Day
             * @description M_c/A of a constant moment, as the change of Ω it alone makes, deg/s per day (positive spins up for Ω > 0)
             * @default 0
             */
            constant_deg_s_per_day: number;
            /**
             * Linear Per Day
             * @description k/A of the dissipative moment −kω₁, 1/day: alone it gives (4.1) with τ = 1/(k/A)
             * @default 0
             */
            linear_per_day: number;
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
        /** FitComparisonOut */
        FitComparisonOut: {
            /** Figures */
            figures?: {
                [key: string]: {
                    [key: string]: unknown;
                };
            } | null;
            /** Fits */
            fits: components["schemas"]["ComparedFitOut"][];
            /**
             * Intervals
             * @description Intervals matched by label, in the order they first appear
             */
            intervals: components["schemas"]["IntervalComparisonOut"][];
            /** Reference Fit Id */
            reference_fit_id: string;
            /** Summary Differences */
            summary_differences: components["schemas"]["SummaryDifferenceOut"][];
            /** Warnings */
            warnings: string[];
        };
        /**
         * FitComparisonRequest
         * @description Two or more stored fits (of one dataset with other options, or of different datasets);
         *     the first is the reference every difference is taken from.
         */
        FitComparisonRequest: {
            /**
             * Fit Ids
             * @description Ids of the stored fits; the first is the reference
             */
            fit_ids: string[];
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
             * Excluded Points
             * @description Points to leave out of the fit (outliers); each keeps its fitted value and its residual against the curve fitted without it. A fit with exclusions is a new fit: it never replaces the one without
             */
            excluded_points?: components["schemas"]["ExcludedPoint"][];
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
            /**
             * Revision
             * @description The dataset revision whose points were fitted
             * @default 1
             */
            revision: number;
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
        /** FluidCoefficientsOut */
        FluidCoefficientsOut: {
            /**
             * Eps Alpha Per S
             * @description εα of (3.1), 1/s
             */
            eps_alpha_per_s: number;
            /**
             * Tau Days
             * @description 1/(εα), the time constant of (3.1)
             */
            tau_days: number | null;
        };
        /**
         * FluidDamperIn
         * @description The cavity with viscous fluid of example 1, §3: m = Rω̈ + ω×(Rω̇) on the body.
         *
         *     The averaged laws need only (R₂₂ + R₃₃)/A; the full equations (1.1)–(1.2) need the whole
         *     symmetric tensor R, given per unit axial moment A (R/A in seconds, the analysts' form of
         *     R in kg·m²·s: divide each entry by A in kg·m²). Give either or both; with the tensor, the
         *     averaged laws use its R₂₂ + R₃₃ and a ``r22_plus_r33_over_a`` given beside it must agree.
         */
        FluidDamperIn: {
            /**
             * R Over A S
             * @description The whole tensor R/A in the body axes Ox₁x₂x₃, seconds, as six entries [R₁₁, R₂₂, R₃₃, R₁₂, R₁₃, R₂₃]/A (R in kg·m²·s divided by A in kg·m²); symmetric positive semi-definite (R = 0 is the rigid body). Needed by the full equations (POST /api/v1/orientation/simulate)
             */
            r_over_a_s?: number[] | null;
            /**
             * R22 Plus R33 Over A
             * @description (R₂₂ + R₃₃)/A of Chernousko's matrix R, in seconds (0 to 1e+09 s; the small parameter ε absorbed); εα = 2ω₀²((R₂₂ + R₃₃)/A)(1 − λ)/(4 − 3λ) of (3.1). Optional when r_over_a_s is given
             */
            r22_plus_r33_over_a?: number | null;
            /**
             * @description discriminator enum property added by openapi-typescript
             * @enum {string}
             */
            type: "fluid";
        };
        /**
         * FlywheelCoefficientsOut
         * @description a, b, c of (3.3) (with c = √κ₂·(4 − 3λ)/(4(1 − λ))).
         */
        FlywheelCoefficientsOut: {
            /** A Per S3 */
            a_per_s3: number;
            /** B Per S */
            b_per_s: number;
            /** C Per S */
            c_per_s: number;
            /** J Over A */
            j_over_a: number;
            /**
             * Tau Exponential Days
             * @description b²/(εa): τ of the κ₂ = 0, |Ω| ≪ b exponential limit; null if κ₂ > 0 or without dissipation
             */
            tau_exponential_days: number | null;
        };
        /**
         * FlywheelDamperIn
         * @description The elastic flywheel damper of example 2, §3: q̈ + κ₁q̇ + κ₂q + n·ω̇ = 0.
         */
        FlywheelDamperIn: {
            /**
             * Axis
             * @description Unit vector n = [n₁, n₂, n₃] of the flywheel axis in the body frame Ox₁x₂x₃ (dimensionless, |n| = 1 to within 1e-6; not normalised for you)
             */
            axis: number[];
            /**
             * J Over A
             * @description ε = J/A, the flywheel's axial moment over the carrier's axial moment (dimensionless, 0 ≤ ε < 1)
             */
            j_over_a: number;
            /**
             * Kappa1 Per S
             * @description κ₁ = g₁/J, viscous friction of the flywheel, 1/s (0 to 10000: a friction time of at least 0.1 ms; 0 switches the dissipation off)
             */
            kappa1_per_s: number;
            /**
             * Kappa2 Per S2
             * @description κ₂ = g₂/J, stiffness of the flywheel's spring, 1/s² (0 to 1e+08: a spring period of at least a millisecond)
             */
            kappa2_per_s2: number;
            /**
             * @description discriminator enum property added by openapi-typescript
             * @enum {string}
             */
            type: "flywheel";
        };
        /** ForecastOut */
        ForecastOut: {
            /**
             * Computed At
             * Format: date-time
             */
            computed_at: string;
            /** Confidence */
            confidence: number;
            /**
             * Interval Label
             * @description The current (last) interval, the one refitted
             */
            interval_label: string;
            /**
             * Last Measurement At
             * Format: date-time
             * @description Date of the last sample; for a log without dates, when it was appended
             */
            last_measurement_at: string;
            /** N Points */
            n_points: number;
            /** N Spinups In Horizon */
            n_spinups_in_horizon: number | null;
            /** Omega0 Deg S */
            omega0_deg_s: number | null;
            /**
             * Omega1 Deg S
             * @description The fitted rate at the last measurement, deg/s
             */
            omega1_deg_s: number | null;
            /** Omega1 Measured Deg S */
            omega1_measured_deg_s: number;
            /**
             * Respin Due At
             * @description When |Ω| reaches the threshold at the stated confidence (the re-spin is due): before it |Ω| stays above the threshold with that probability
             */
            respin_due_at: string | null;
            /**
             * Respin Interval
             * @description Central prediction interval (of the stated confidence) of the crossing
             */
            respin_interval: (string | null)[];
            /** Respin Median At */
            respin_median_at: string | null;
            /**
             * Revision
             * @description The dataset revision refitted
             */
            revision: number;
            /** Sigma Deg S */
            sigma_deg_s: number | null;
            /** Tau Ci95 Days */
            tau_ci95_days: (number | null)[];
            /** Tau Days */
            tau_days: number | null;
            /** Threshold Deg S */
            threshold_deg_s: number;
            /** Warnings */
            warnings: string[];
        };
        /**
         * GridOut
         * @description Arrays over the grid: row i for delta_a[i], column j for delta_c[j].
         */
        GridOut: {
            /**
             * Criterion
             * @description Δ_A/A − Δ_C/C₁ of (4.9)
             */
            criterion: number[][];
            /**
             * Delta A
             * @description kg·m²
             */
            delta_a: number[];
            /**
             * Delta C
             * @description kg·m²
             */
            delta_c: number[];
            /**
             * Metric Averaged
             * @description The metric from (4.5)/(4.4)
             */
            metric_averaged: number[][];
            /**
             * Metric Full
             * @description The metric from the full equations; null where a cell's integration failed
             */
            metric_full: (number | null)[][];
            /**
             * Region
             * @description D above the line Δ_A = k·Δ_C (4.10), where condition (4.8) holds and the nutation decreases; N below it; L on the line, within a relative tolerance: |Δ_A/A − Δ_C/C₁| ≤ 1e-09·max(|Δ_A/A|, |Δ_C/C₁|) (rounding noise cannot decide between D and N there)
             */
            region: ("D" | "N" | "L")[][];
        };
        /** Histogram */
        Histogram: {
            /** Counts */
            counts: number[];
            /** Edges */
            edges: number[];
        };
        /** IdentifiedValueOut */
        IdentifiedValueOut: {
            /**
             * Branch
             * @description "monotone" (R, J/A), or for κ₁, κ₂ on which side of the fastest-damping value: "below-optimum", "above-optimum"
             */
            branch: string;
            /**
             * Damper
             * @description The damper with this value, in the shape of the orientation routes' damper (to simulate with it)
             */
            damper: {
                [key: string]: unknown;
            };
            /**
             * Interval
             * @description [lo, hi]: the part of {p : τ_lo ≤ τ(p) ≤ τ_hi} that holds the value; null where it reaches the edge of the admissible range
             */
            interval: (number | null)[];
            /**
             * Value
             * @description The free parameter, in its unit
             */
            value: number;
        };
        /**
         * IdentifyDamperIn
         * @description The damper model with the parameters the analyst knows; the free one is left out.
         */
        IdentifyDamperIn: {
            /**
             * Axis
             * @description Unit axis n of the flywheel (body frame)
             */
            axis?: number[] | null;
            /**
             * J Over A
             * @description ε = J/A (flywheel)
             */
            j_over_a?: number | null;
            /**
             * Kappa1 Per S
             * @description κ₁, 1/s (flywheel)
             */
            kappa1_per_s?: number | null;
            /**
             * Kappa2 Per S2
             * @description κ₂, 1/s² (flywheel)
             */
            kappa2_per_s2?: number | null;
            /**
             * Type
             * @enum {string}
             */
            type: "fluid" | "flywheel";
        };
        /** IdentifyOut */
        IdentifyOut: {
            /**
             * Confidence Set
             * @description {p : τ_lo ≤ τ(p) ≤ τ_hi} as disjoint intervals
             */
            confidence_set: (number | null)[][];
            /** Free Parameter */
            free_parameter: string;
            /** Lambda */
            lambda: number;
            /** Law */
            law: string;
            /** Message */
            message: string;
            /** Omega Range Deg S */
            omega_range_deg_s: number[];
            /** Omega0 Deg S */
            omega0_deg_s: number;
            /**
             * Optimum
             * @description κ₁* or κ₂*, the fastest-damping value
             */
            optimum: number | null;
            /**
             * Refined
             * @description Refined against fits of (4.2) to the averaged law
             */
            refined: boolean;
            /**
             * Solutions
             * @description Every value that reproduces τ (κ₁ and κ₂ can have two); empty if none
             */
            solutions: components["schemas"]["IdentifiedValueOut"][];
            /** Success */
            success: boolean;
            /** Tau Ci95 Days */
            tau_ci95_days: (number | null)[];
            /** Tau Days */
            tau_days: number;
            /**
             * Tau Reachable Days
             * @description The shortest and longest τ the free parameter can give (null: unbounded)
             */
            tau_reachable_days: (number | null)[];
        };
        /**
         * IdentifyRequest
         * @description A fitted τ with its interval, and the damper parameter that should reproduce it.
         *
         *     From a stored fit (``dataset_id``, ``fit_id``, ``interval``): τ, its interval, the measured
         *     rates, λ and ω₀ are the fit's, and the value is refined against fits of (4.2) to the
         *     averaged law at the fit's own times. Given (``tau_days``, ``tau_ci95_days``,
         *     ``omega_range_deg_s``): the closed-form inversion of the law's decay time.
         */
        IdentifyRequest: {
            damper: components["schemas"]["IdentifyDamperIn"];
            /** Dataset Id */
            dataset_id?: string | null;
            /** Fit Id */
            fit_id?: string | null;
            /**
             * Free Parameter
             * @description The one parameter left free: r22_plus_r33_over_a (fluid), or j_over_a, kappa1_per_s, kappa2_per_s2 (flywheel)
             * @enum {string}
             */
            free_parameter: "r22_plus_r33_over_a" | "j_over_a" | "kappa1_per_s" | "kappa2_per_s2";
            /**
             * Interval
             * @description Label of the fitted interval; null: the first
             */
            interval?: string | null;
            /**
             * Lambda
             * @description λ = A/C
             */
            lambda?: number | null;
            /**
             * Law
             * @description The averaged law: cos²β₀ kept, or (3.1)/(3.3)
             * @default exact-average
             * @enum {string}
             */
            law: "exact-average" | "closed-form";
            /**
             * Omega Range Deg S
             * @description The measured rates [lo, hi], deg/s
             */
            omega_range_deg_s?: number[] | null;
            /**
             * Omega0 Deg S
             * @description Orbital rate ω₀, deg/s
             */
            omega0_deg_s?: number | null;
            /**
             * Tau Ci95 Days
             * @description [lo, hi] interval of τ, days; null for an open end
             */
            tau_ci95_days?: (number | null)[] | null;
            /**
             * Tau Days
             * @description The fitted τ, days
             */
            tau_days?: number | null;
        };
        /**
         * Identity
         * @description Who the request's token is: what the dashboard shows and which actions it offers.
         */
        Identity: {
            /** Name */
            name: string;
            role: components["schemas"]["Role"];
            /** Token Id */
            token_id: string;
        };
        /** IntervalComparisonOut */
        IntervalComparisonOut: {
            /**
             * Differences
             * @description Every fit after the reference, minus the reference
             */
            differences: components["schemas"]["TauDifferenceOut"][];
            /**
             * Fits
             * @description In the order of fit_ids
             */
            fits: components["schemas"]["IntervalTauOut"][];
            /** Label */
            label: string;
        };
        /** IntervalFitOut */
        IntervalFitOut: {
            /**
             * Aic
             * @description N ln(χ²/N) + 2k, k = 2 (lmfit's convention); unweighted χ² = L in (deg/s)², so compare only fits of the same data
             */
            aic?: number | null;
            /**
             * Bic
             * @description N ln(χ²/N) + k ln N, k = 2 (lmfit's convention)
             */
            bic?: number | null;
            /**
             * Chi2 P Value
             * @description Weighted fits: P(χ²_{N−2} ≥ χ²), the χ² test of the stated sigma; below 0.01 the sigma is rejected and a warning says the intervals that take it as exact are too narrow. Null for unweighted fits and N = 2
             */
            chi2_p_value?: number | null;
            /** Chi2 Reduced */
            chi2_reduced: number | null;
            /** Ci Method */
            ci_method: string;
            /**
             * Covariance Deg S Days
             * @description Covariance of (Ω₀ in deg/s, τ in days): [[(deg/s)², deg/s·day], [deg/s·day, day²]]
             */
            covariance_deg_s_days?: number[][] | null;
            /**
             * Durbin Watson
             * @description Σ(eᵢ − eᵢ₋₁)²/Σeᵢ² of the residuals (divided by sigma if weighted)
             */
            durbin_watson?: number | null;
            /**
             * Excluded
             * @description Per point: left out of the fit
             */
            excluded?: boolean[] | null;
            /** Fitted Deg S */
            fitted_deg_s: number[];
            /** Label */
            label: string;
            /**
             * Leverage
             * @description Per point: hᵢ of the hat matrix of the linearised model (the fitted points' sum is 2); for an excluded point the variance of the curve there over s²
             */
            leverage?: number[] | null;
            /** Message */
            message: string;
            /**
             * N Fitted
             * @description Points the fit used: N minus the excluded
             */
            n_fitted?: number | null;
            /** N Points */
            n_points: number;
            /** Omega0 Deg S */
            omega0_deg_s: number | null;
            /** Omega0 Stderr Deg S */
            omega0_stderr_deg_s: number | null;
            /**
             * Omega0 Stderr Scaled Deg S
             * @description Weighted fits: the standard error of Ω₀ with the sigma scaled by √χ²ᵣ (covariance times χ²ᵣ, as lmfit does by default)
             */
            omega0_stderr_scaled_deg_s?: number | null;
            /**
             * Omega0 Tau Correlation
             * @description Correlation coefficient of Ω₀ and τ from the fit's covariance
             */
            omega0_tau_correlation?: number | null;
            /**
             * Omega0 Wald Ci95 Deg S
             * @description [lo, hi] Wald interval of Ω₀
             */
            omega0_wald_ci95_deg_s?: number[] | null;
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
             * Runs Test N Runs
             * @description Runs of equal sign, R
             */
            runs_test_n_runs?: number | null;
            /**
             * Runs Test P Value
             * @description Exact two-sided p-value of the runs test of the residuals' signs in time order (Wald–Wolfowitz); null when the residuals do not take both signs
             */
            runs_test_p_value?: number | null;
            /**
             * Sigma Deg S
             * @description √(L/N), the paper's quality measure
             */
            sigma_deg_s: number | null;
            /**
             * Standardized Residuals
             * @description Per point: rᵢ/(s√(1 − hᵢ)) (fitted) or rᵢ/(s√(1 + hᵢ)) (excluded)
             */
            standardized_residuals?: number[] | null;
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
            /**
             * Tau Ci95 Scaled Days
             * @description Weighted fits: [lo, hi], the 95% profile interval of τ with the sigma scaled by √χ²ᵣ, {τ : (χ²(τ) − χ²_min)/χ²ᵣ ≤ F(1, N − 2; 0.95)} (for a constant sigma the unweighted fit's interval); null where open, and null for unweighted fits
             */
            tau_ci95_scaled_days?: (number | null)[] | null;
            /** Tau Days */
            tau_days: number | null;
            /** Tau Stderr Days */
            tau_stderr_days: number | null;
            /**
             * Tau Stderr Scaled Days
             * @description Weighted fits: the standard error of τ with the sigma scaled by √χ²ᵣ
             */
            tau_stderr_scaled_days?: number | null;
            /**
             * Tau Wald Ci95 Days
             * @description [lo, hi] Wald interval of τ, beside the profile one (tau_ci95_days)
             */
            tau_wald_ci95_days?: number[] | null;
            /**
             * Wald Method
             * @description student-t (unweighted: estimate ± t(N − 2; 0.975)·stderr) or normal (weighted, sigma exact: ± 1.960·stderr)
             */
            wald_method?: string | null;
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
        /**
         * IntervalTauOut
         * @description One fit's τ of the interval; null fields where that fit has no such interval.
         */
        IntervalTauOut: {
            /** Fit Id */
            fit_id: string;
            /** N Fitted */
            n_fitted?: number | null;
            /** Present */
            present: boolean;
            /**
             * Tau Ci95 Days
             * @description Profile [lo, hi]
             */
            tau_ci95_days?: (number | null)[] | null;
            /** Tau Days */
            tau_days?: number | null;
            /** Tau Stderr Days */
            tau_stderr_days?: number | null;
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
        /** InvalidSample */
        InvalidSample: {
            /** Reason */
            reason: string;
            /**
             * Sample
             * @description Index of the sample in the study
             */
            sample: number;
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
            kind: "design-map" | "satellite-simulation" | "monte-carlo" | "refit" | "watch-refit";
            /**
             * Name
             * @description The analyst's name for the job, or null
             */
            name: string | null;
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
            /**
             * Name
             * @description The analyst's name for the job (one line), shown wherever it is listed
             */
            name?: string | null;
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
            /**
             * Created By
             * @description Name of the token that submitted the job
             */
            created_by: string | null;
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
            kind: "design-map" | "satellite-simulation" | "monte-carlo" | "refit" | "watch-refit";
            /**
             * Name
             * @description The analyst's name for the job, or null
             */
            name: string | null;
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
            result: (components["schemas"]["DesignMapJobResult"] | components["schemas"]["SatelliteSimulationJobResult"] | components["schemas"]["MonteCarloJobResult"] | components["schemas"]["RefitJobResult"] | components["schemas"]["WatchRefitJobResult"]) | null;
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
        /** LimitedBy */
        LimitedBy: {
            /**
             * Max
             * @description What sets the upper bound, e.g. "cos²β₀ ≥ 0.99"
             */
            max: string;
            /**
             * Min
             * @description What sets the lower bound, e.g. "resonance l=1 (2.7)"
             */
            min: string;
        };
        /**
         * LineOut
         * @description Two points of the line Δ_A = k·Δ_C (4.10) at the ends of the Δ_C range.
         */
        LineOut: {
            /**
             * Delta A
             * @description kg·m²
             */
            delta_a: number[];
            /**
             * Delta C
             * @description kg·m²
             */
            delta_c: number[];
        };
        /**
         * MonteCarloJobResult
         * @description A Monte Carlo study: the distribution of τ (satellite) or of the nutation metric.
         */
        MonteCarloJobResult: {
            histogram: components["schemas"]["Histogram"] | null;
            /**
             * Invalid
             * @description The first invalid samples, with why
             */
            invalid: components["schemas"]["InvalidSample"][];
            /**
             * @description discriminator enum property added by openapi-typescript
             * @enum {string}
             */
            kind: "monte-carlo";
            /**
             * Max
             * @description Absent when no sample is valid
             * @default null
             */
            max: number | null;
            /** Mean */
            mean: number | null;
            /**
             * Min
             * @description Absent when no sample is valid
             * @default null
             */
            min: number | null;
            /**
             * Model
             * @enum {string}
             */
            model: "satellite" | "coaxial";
            /** N Invalid */
            n_invalid: number;
            /** N Samples */
            n_samples: number;
            /** N Valid */
            n_valid: number;
            /**
             * Parameters
             * @description The drawn value of each dispersed parameter, one per sample
             */
            parameters: {
                [key: string]: unknown[];
            };
            /**
             * Percentiles
             * @description By percentile, as text (e.g. "50")
             */
            percentiles: {
                [key: string]: number;
            };
            /**
             * Quantity
             * @description "tau", or the coaxial nutation metric
             */
            quantity: string;
            /** Seed */
            seed: number;
            /** Std */
            std: number | null;
            /** Unit */
            unit: string;
            /**
             * Values
             * @description One per sample; null where it failed
             */
            values: (number | null)[];
        };
        /**
         * OrientationPresetOut
         * @description The paper's parameters, ready to post to the routes above.
         */
        OrientationPresetOut: {
            damper: components["schemas"]["FlywheelDamperIn"];
            /** Duration Days */
            duration_days: number;
            /** @description A viscous-fluid damper with τ = 1/(εα) equal to the paper's mean τ */
            fluid_damper: components["schemas"]["FluidDamperIn"];
            /** Lambda */
            lambda: number;
            /** N Points */
            n_points: number;
            /**
             * Notes
             * @description Where the values come from
             */
            notes: string;
            /** Omega Initial Deg S */
            omega_initial_deg_s: number;
            /** Omega0 Deg S */
            omega0_deg_s: number;
            /** Rtol */
            rtol: number;
        };
        /**
         * OrientationSimulationOut
         * @description The full equations (1.1)–(1.2) with either damper against the averaged theory.
         *
         *     Every series has one value per entry of ``t_days``; values that do not exist (the trend of
         *     a run shorter than one orbital revolution) are null.
         */
        OrientationSimulationOut: {
            /** @description With evolution: the full equations beside (2.8) per orbital revolution, and their deviation on each stretch between passages */
            across_resonance?: components["schemas"]["AcrossResonanceOut"] | null;
            applicability: components["schemas"]["ApplicabilityOut"];
            /**
             * Averaged Deg S
             * @description Ω(t) of the exact averaged law (2.8)/(2.9), the external moment's ⟨m₁⟩ included; across resonances integrated through them (null after a singular point where it stops)
             */
            averaged_deg_s: (number | null)[];
            /** Beta Deg */
            beta_deg: number[];
            /** Beta0 Initial Deg */
            beta0_initial_deg: number;
            /**
             * Closed Form Deg S
             * @description Ω(t) of the closed form: (3.4) for the flywheel ((2.9) with cos²β₀ ≈ 1 when an external moment is given), (3.1) with the moment for the fluid damper
             */
            closed_form_deg_s: number[];
            /**
             * Damper Type
             * @description Flywheel: the damper's own equation; fluid: the moment m = Rω̈ + ω×(Rω̇)
             * @enum {string}
             */
            damper_type: "flywheel" | "fluid";
            /** Delta Deg */
            delta_deg: number[];
            /** @description When the run starts below the largest resonance or reaches it: (2.8) between and through the resonances (null: the run stays above them) */
            evolution?: components["schemas"]["AveragedEvolutionOut"] | null;
            /**
             * Figures
             * @description With ?figures=true: omega, orientation_error, residuals, beta0, and across_resonance when the run meets a resonance
             */
            figures?: {
                [key: string]: {
                    [key: string]: unknown;
                };
            } | null;
            /**
             * Fitted Tau Averaged Days
             * @description τ of the same fit to the averaged law on the same samples
             */
            fitted_tau_averaged_days: number | null;
            /**
             * Fitted Tau Days
             * @description τ of the spin-decay fit (4.2) to the simulated ω₁ (every sample of the run)
             */
            fitted_tau_days: number | null;
            /**
             * Invariant Drift
             * @description max |h + E_d − W − h(0)| / max(|h(0)|, ω₀²): drift of the Jacobi integral plus the energy the damper dissipated minus the work W of the external moment, a check of the integration
             */
            invariant_drift: number | null;
            /**
             * Max Relative Deviation
             * @description max |trend − averaged| / |averaged| where the trend exists (O(ε) over times ~1/ε by the averaging theorem)
             */
            max_relative_deviation: number | null;
            /** Message */
            message: string;
            /**
             * N Samples Run
             * @description Samples of the run the series were decimated from
             */
            n_samples_run: number;
            /** Nfev */
            nfev: number;
            /** Nsteps */
            nsteps: number;
            /**
             * Omega1 Deg S
             * @description ω₁ of the full solution
             */
            omega1_deg_s: number[];
            /**
             * Omega1 Trend Deg S
             * @description Slow trend of ω₁: the means over consecutive orbital revolutions, interpolated to the samples between the first and the last mid-revolution time (null within half a revolution of either end)
             */
            omega1_trend_deg_s: (number | null)[];
            /**
             * Orientation Error Deg
             * @description Angle between the symmetry axis Ox₁ and the local vertical −OX₃
             */
            orientation_error_deg: number[];
            /** P0 Initial Deg S */
            p0_initial_deg_s: number;
            /**
             * Residual Deg S
             * @description trend − averaged
             */
            residual_deg_s: (number | null)[];
            /** Success */
            success: boolean;
            /** Synchronous Limit Days */
            synchronous_limit_days: number | null;
            /** T Days */
            t_days: number[];
            /**
             * Tau Exponential Days
             * @description b²/(εa), the κ₂ = 0 exponential limit of (3.4); null if κ₂ > 0
             */
            tau_exponential_days: number | null;
            /**
             * Tau Local Days
             * @description −Ω/Ω̇ of (3.3) along the averaged law, days
             */
            tau_local_days: (number | null)[];
            /** Warnings */
            warnings: string[];
        };
        /**
         * PrecessionOut
         * @description The conical precession (2.3) at one Ω.
         */
        PrecessionOut: {
            /**
             * Beta0 Deg
             * @description Tilt β₀(Ω) = arcsin(λΩ/(ω₀(4 − 3λ))) of the symmetry axis from the local vertical, deg; null where the precession does not exist
             */
            beta0_deg: number | null;
            /**
             * Cos2 Beta0
             * @description cos²β₀, the factor dropped in (3.1)/(3.3)
             */
            cos2_beta0: number | null;
            /**
             * Existence Limit Deg S
             * @description ω₀|4 − 3λ|/λ: (2.3) needs |Ω| below it
             */
            existence_limit_deg_s: number;
            /**
             * Exists
             * @description |λΩ| < ω₀|4 − 3λ|, the existence condition of (2.3)
             */
            exists: boolean;
            /**
             * In Applicability Domain
             * @description Whether |Ω| lies in the domain of the exponential law (4.1) (cos²β₀ ≥ 0.99, above the largest resonance)
             */
            in_applicability_domain: boolean;
            /** Omega Deg S */
            omega_deg_s: number;
            /** Omega Over Omega0 */
            omega_over_omega0: number;
            /**
             * P0 Deg S
             * @description Rate P₀ = 4(1 − λ)Ω/(4 − 3λ) of the spin angle γ in the orbital frame, deg/s
             */
            p0_deg_s: number;
            /**
             * Transverse Rate Deg S
             * @description Amplitude ω₀cos β₀ of ω₂ = ω₀cos β₀ cos γ and ω₃ = −ω₀cos β₀ sin γ, deg/s
             */
            transverse_rate_deg_s: number | null;
        };
        /** PrecessionRequest */
        PrecessionRequest: {
            /**
             * Lambda
             * @description λ = A/C, axial over equatorial moment of inertia (the theory needs 0 < λ < 1)
             */
            lambda: number;
            /**
             * Omega Deg S
             * @description Spin rate Ω = ω₁, deg/s
             */
            omega_deg_s: number;
            /**
             * Omega0 Deg S
             * @description Orbital rate ω₀, deg/s (0.067 for the paper's 90-minute orbit)
             */
            omega0_deg_s: number;
        };
        /**
         * PresetOut
         * @description The §4 example of the coaxial paper, ready to post to the simulate and map routes.
         */
        PresetOut: {
            /**
             * Candidates
             * @description Seven illustrative design points, four in D and three in N. The coordinates of the points of Fig. 3 are not in the text (the figure did not survive), so these are not the paper's points.
             */
            candidates: components["schemas"]["CandidateIn"][];
            /**
             * Delta A Range
             * @description kg·m²
             */
            delta_a_range: [
                number,
                number
            ];
            /**
             * Delta C Range
             * @description kg·m²
             */
            delta_c_range: [
                number,
                number
            ];
            inputs: components["schemas"]["CoaxialInputs"];
            /**
             * Metric
             * @enum {string}
             */
            metric: "mean_theta2" | "final_theta" | "max_theta";
            /** N A */
            n_a: number;
            /** N C */
            n_c: number;
            /** Notes */
            notes: string[];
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
        /** RankedCandidateOut */
        RankedCandidateOut: {
            /**
             * Criterion
             * @description Δ_A/A − Δ_C/C₁ of (4.9)
             */
            criterion: number;
            /**
             * Delta A
             * @description kg·m²
             */
            delta_a: number;
            /**
             * Delta C
             * @description kg·m²
             */
            delta_c: number;
            /** Label */
            label: string;
            /** Metric Averaged */
            metric_averaged: number | null;
            /** Metric Full */
            metric_full: number | null;
            /**
             * Rank
             * @description 1 farthest above the line (largest criterion)
             */
            rank: number;
            /**
             * Region
             * @description D above the line Δ_A = k·Δ_C (4.10), where condition (4.8) holds and the nutation decreases; N below it; L on the line, within a relative tolerance: |Δ_A/A − Δ_C/C₁| ≤ 1e-09·max(|Δ_A/A|, |Δ_C/C₁|) (rounding noise cannot decide between D and N there)
             * @enum {string}
             */
            region: "D" | "N" | "L";
            /**
             * Signed Distance
             * @description Distance from the line, positive above, kg·m²
             */
            signed_distance: number;
        };
        /**
         * ReferenceOut
         * @description The chosen metric for constant inertias (Δ_A = Δ_C = 0), the reference of Fig. 4.
         */
        ReferenceOut: {
            /** Metric Averaged */
            metric_averaged: number;
            /** Metric Full */
            metric_full: number | null;
        };
        /**
         * RefitItem
         * @description One dataset of a refit: its new fit's id and summary, or why it was not fitted.
         */
        RefitItem: {
            /**
             * Chi2
             * @default null
             */
            chi2: number | null;
            /** Dataset Id */
            dataset_id: string;
            /**
             * Dataset Name
             * @description The dataset's name when the job ran (absent in early results)
             * @default null
             */
            dataset_name: string | null;
            /**
             * Dof
             * @default null
             */
            dof: number | null;
            /** Error */
            error: string | null;
            /** Fit Id */
            fit_id: string | null;
            /**
             * N Intervals
             * @default null
             */
            n_intervals: number | null;
            /**
             * P Value
             * @default null
             */
            p_value: number | null;
            /**
             * Tau Mean Days
             * @default null
             */
            tau_mean_days: number | null;
            /**
             * Tau Std Days
             * @default null
             */
            tau_std_days: number | null;
            /**
             * Tau Weighted Days
             * @default null
             */
            tau_weighted_days: number | null;
            /**
             * Tau Weighted Stderr Days
             * @default null
             */
            tau_weighted_stderr_days: number | null;
        };
        /**
         * RefitJobResult
         * @description A refit of many stored datasets with one set of fit options.
         */
        RefitJobResult: {
            /** Items */
            items: components["schemas"]["RefitItem"][];
            /**
             * @description discriminator enum property added by openapi-typescript
             * @enum {string}
             */
            kind: "refit";
            /** N Datasets */
            n_datasets: number;
            /** N Fitted */
            n_fitted: number;
            /** N Rejected */
            n_rejected: number;
            /**
             * Options
             * @description The fit options, as the fit route takes them
             */
            options: {
                [key: string]: unknown;
            };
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
         * RequiredMomentsOut
         * @description The linear and the constant moment that would each, alone, explain the observed τ.
         */
        RequiredMomentsOut: {
            /**
             * Constant Deg S Per Day
             * @description M_c/A that takes Ω from Ω₀ to Ω₀e^(−T/τ) over the interval T, deg/s per day (a constant moment brakes linearly: it cannot follow (4.2) over the interval)
             */
            constant_deg_s_per_day: number;
            /**
             * Constant Largest Gap At Days
             * @description Time after the start of the interval at which that gap is largest, days
             */
            constant_largest_gap_at_days: number;
            /**
             * Constant Largest Gap Deg S
             * @description Largest |Ω| gap over the interval between the constant moment's straight line and the exponential (4.2) it replaces, deg/s: measurements this much apart tell the two laws apart
             */
            constant_largest_gap_deg_s: number;
            /**
             * Constant N M
             * @description M_c = A·(M_c/A), N·m (null without A)
             */
            constant_n_m: number | null;
            /**
             * Figures
             * @description With ?figures=true: omega (Ω(t) over the interval under each moment alone, beside the observed exponential)
             */
            figures?: {
                [key: string]: {
                    [key: string]: unknown;
                };
            } | null;
            /** Interval Days */
            interval_days: number;
            /**
             * Linear N M S
             * @description k = A·(k/A), N·m·s (null without A)
             */
            linear_n_m_s: number | null;
            /**
             * Linear Per Day
             * @description k/A = 1/τ of the moment −kω₁, 1/day
             */
            linear_per_day: number;
            /** Omega Initial Deg S */
            omega_initial_deg_s: number;
            /** Tau Days */
            tau_days: number;
        };
        /**
         * RequiredMomentsRequest
         * @description An observed decay time τ of (4.1) over one free-motion interval (§4: 5.9–10 days).
         */
        RequiredMomentsRequest: {
            /**
             * A Kg M2
             * @description Axial moment of inertia A, to answer in N·m too
             */
            a_kg_m2?: number | null;
            /**
             * Interval Days
             * @description Length of the interval the constant moment is matched over
             */
            interval_days: number;
            /**
             * Omega Initial Deg S
             * @description Ω₀ at the start of the interval, deg/s (not 0)
             */
            omega_initial_deg_s: number;
            /**
             * Tau Days
             * @description Observed τ, days (at least 1e-3)
             */
            tau_days: number;
        };
        /** ResonanceOut */
        ResonanceOut: {
            /**
             * Beta0 Deg
             * @description β₀(Ω) at the resonance, deg
             */
            beta0_deg: number;
            /**
             * Condition
             * @description "(2.7)" or "(2.6)"
             */
            condition: string;
            /**
             * Kind
             * @description "natural frequency" or "commensurability" (lω₀ + mP₀ = 0)
             */
            kind: string;
            /**
             * L
             * @description (2.7): harmonic of the spin angle; (2.6): of the orbit (× ω₀)
             */
            l: number;
            /**
             * M
             * @description (2.6): harmonic of the spin angle (× P₀); null for (2.7)
             */
            m: number | null;
            /**
             * Omega Deg S
             * @description The resonant spin rate Ω > 0, deg/s
             */
            omega_deg_s: number;
            /** Omega Over Omega0 */
            omega_over_omega0: number;
            /**
             * P0 Deg S
             * @description P₀(Ω) at the resonance, deg/s
             */
            p0_deg_s: number;
        };
        /**
         * ResonancePassageOut
         * @description A regular resonant point that the solution of (2.8) crossed.
         */
        ResonancePassageOut: {
            /**
             * Direction
             * @description Whether |Ω| falls or rises there
             * @enum {string}
             */
            direction: "down" | "up";
            /**
             * Omega Deg S
             * @description Signed Ω at the crossing, ±Ω_r, deg/s
             */
            omega_deg_s: number;
            /**
             * Rate Deg S Per Day
             * @description Ω̇ = F(Ω_r) at the crossing, deg/s per day
             */
            rate_deg_s_per_day: number;
            resonance: components["schemas"]["ResonanceOut"];
            /**
             * T Days
             * @description Time of the crossing, days
             */
            t_days: number;
        };
        /** ResonancesOut */
        ResonancesOut: {
            /** Condition */
            condition: string;
            /**
             * Resonances
             * @description Sorted by Ω
             */
            resonances: components["schemas"]["ResonanceOut"][];
        };
        /** ResonancesRequest */
        ResonancesRequest: {
            /**
             * L Max
             * @description (2.7): spin harmonics l = 1..l_max; (2.6): orbital harmonics |l| ≤ l_max (at most 200)
             * @default 8
             */
            l_max: number;
            /**
             * Lambda
             * @description λ = A/C, axial over equatorial moment of inertia (the theory needs 0 < λ < 1)
             */
            lambda: number;
            /**
             * M Max
             * @description Given: the conditions (2.6) with spin harmonics 0 ≤ m ≤ m_max, for perturbations periodic in the orbital position u = ω₀t; null: the conditions (2.7)
             */
            m_max?: number | null;
            /**
             * Omega0 Deg S
             * @description Orbital rate ω₀, deg/s (0.067 for the paper's 90-minute orbit)
             */
            omega0_deg_s: number;
        };
        /** RespinEventOut */
        RespinEventOut: {
            /**
             * After Days
             * @description Days from now
             */
            after_days: number;
            /**
             * Date
             * Format: date-time
             * @description When to spin up
             */
            date: string;
            /**
             * Delta Omega Mean Deg S
             * @description Mean Δω = Ω_r − |Ω| it costs
             */
            delta_omega_mean_deg_s: number;
            /**
             * P Exit Before
             * @description Probability that |Ω| left the domain in the free interval that ends here
             */
            p_exit_before: number;
            /**
             * Rate After Deg S
             * @description |Ω| the spin-up restores
             */
            rate_after_deg_s: number;
            /**
             * Rate Before Deg S
             * @description Median |Ω| just before the spin-up
             */
            rate_before_deg_s: number;
            /**
             * Rate Before Low Deg S
             * @description The (1 − confidence) quantile of |Ω| just before: ≈ Ω_min by construction
             */
            rate_before_low_deg_s: number;
        };
        /** RespinForecastOut */
        RespinForecastOut: {
            /** Confidence */
            confidence: number;
            /**
             * Lower Deg S
             * @description Lower end of the central band
             */
            lower_deg_s: number[];
            /** Median Deg S */
            median_deg_s: number[];
            /**
             * T Days
             * @description Days from now; a spin-up's time appears twice
             */
            t_days: number[];
            /** Upper Deg S */
            upper_deg_s: number[];
        };
        /** RespinPlanOut */
        RespinPlanOut: {
            /**
             * Cadence Days
             * @description Time between two spin-ups after the first
             */
            cadence_days: number;
            /** Confidence */
            confidence: number;
            /** Figures */
            figures?: {
                [key: string]: {
                    [key: string]: unknown;
                };
            } | null;
            /**
             * First Spinup Days
             * @description May lie beyond the horizon
             */
            first_spinup_days: number;
            forecast: components["schemas"]["RespinForecastOut"];
            /** Horizon Days */
            horizon_days: number;
            /** Message */
            message: string;
            /** N Samples */
            n_samples: number;
            /** N Spinups */
            n_spinups: number;
            /**
             * Now
             * Format: date-time
             */
            now: string;
            /** Omega Max Deg S */
            omega_max_deg_s: number;
            /**
             * Omega Min Deg S
             * @description Lower bound of the domain
             */
            omega_min_deg_s: number;
            /** Omega Now Deg S */
            omega_now_deg_s: number;
            /** Omega Restored Deg S */
            omega_restored_deg_s: number;
            /**
             * P Exit Between Spinups
             * @description Per free interval (before the first spin-up, between two, after the last): probability that |Ω| leaves the domain before the next spin-up
             */
            p_exit_between_spinups: number[];
            /**
             * P Exit Horizon
             * @description Probability of any exit over the horizon
             */
            p_exit_horizon: number;
            /** P Exit Max */
            p_exit_max: number;
            /**
             * Sample Steps
             * @description Samples × (free intervals + forecast times)
             */
            sample_steps: number;
            /** Schedule */
            schedule: components["schemas"]["RespinEventOut"][];
            /** Seed */
            seed: number;
            /** Tau Distribution */
            tau_distribution: string;
            /** Tau Mean Days */
            tau_mean_days: number;
            /** Tau Model */
            tau_model: string;
            /**
             * Tau Source
             * @description Where τ came from
             */
            tau_source: string;
            /** Tau Std Days */
            tau_std_days: number;
            /**
             * Total Delta Omega Deg S
             * @description Mean total Δω over the horizon
             */
            total_delta_omega_deg_s: number;
            /**
             * Total Delta Omega Quantile Deg S
             * @description Its confidence quantile: with that confidence the spin-ups cost no more
             */
            total_delta_omega_quantile_deg_s: number;
            /** Warnings */
            warnings: string[];
        };
        /**
         * RespinPlanRequest
         * @description A re-spin plan from a stored fit, or from an explicit τ mean and spread.
         *
         *     From a fit (``dataset_id`` and ``fit_id``): τ is the mean and sample deviation of the
         *     fitted τ across the fit's intervals (``tau_from: "intervals"``, the paper's reading of
         *     their spread), or one interval's τ and standard error (``"interval"``); λ and ω₀ default
         *     to the fit's, the current rate and date to the fitted curve at the last sample of the last
         *     interval. Explicit: ``tau_mean_days`` and ``tau_std_days``, with ``omega_now_deg_s`` and
         *     ``now``.
         */
        RespinPlanRequest: {
            /**
             * Confidence
             * @description Probability, per free interval, that |Ω| stays ≥ Ω_min until the next spin-up
             * @default 0.95
             */
            confidence: number;
            /**
             * Dataset Id
             * @description Dataset of the stored fit
             */
            dataset_id?: string | null;
            /**
             * Domain Deg S
             * @description [Ω_min, Ω_max] given instead of computed from λ and ω₀, deg/s
             */
            domain_deg_s?: number[] | null;
            /**
             * Fit Id
             * @description The stored fit
             */
            fit_id?: string | null;
            /**
             * Horizon Days
             * @description How far ahead to plan
             * @default 90
             */
            horizon_days: number;
            /**
             * Interval
             * @description Label of the interval for "interval"; null: the last
             */
            interval?: string | null;
            /**
             * Lambda
             * @description λ = A/C, for the domain of (4.1)
             */
            lambda?: number | null;
            /**
             * N Forecast
             * @description Forecast times over the horizon
             * @default 201
             */
            n_forecast: number;
            /**
             * N Samples
             * @description Monte Carlo samples of τ
             * @default 20000
             */
            n_samples: number;
            /**
             * Now
             * @description Date of the current rate (ISO 8601; without an offset, UTC)
             */
            now?: string | null;
            /**
             * Omega Now Deg S
             * @description The current rate |Ω|, deg/s
             */
            omega_now_deg_s?: number | null;
            /**
             * Omega Restored Deg S
             * @description |Ω| a spin-up restores, deg/s, in (Ω_min, Ω_max]; null: Ω_max
             */
            omega_restored_deg_s?: number | null;
            /**
             * Omega0 Deg S
             * @description Orbital rate ω₀, deg/s
             */
            omega0_deg_s?: number | null;
            /**
             * Seed
             * @description Seed of the draws
             * @default 0
             */
            seed: number;
            /**
             * Tau Distribution
             * @description Distribution of τ with that mean and deviation: log-normal, or normal truncated to τ > 0
             * @default lognormal
             * @enum {string}
             */
            tau_distribution: "lognormal" | "normal";
            /**
             * Tau From
             * @description From a fit: the mean and sample standard deviation (n − 1) of τ across its intervals, or one interval's τ and standard error
             * @default intervals
             * @enum {string}
             */
            tau_from: "intervals" | "interval";
            /**
             * Tau Mean Days
             * @description Explicit mean of τ
             */
            tau_mean_days?: number | null;
            /**
             * Tau Model
             * @description Each free interval draws its own τ (the paper's spread between intervals), or one unknown τ holds for the whole horizon
             * @default per-interval
             * @enum {string}
             */
            tau_model: "per-interval" | "common";
            /**
             * Tau Std Days
             * @description Explicit spread of τ
             */
            tau_std_days?: number | null;
        };
        /** RevisionList */
        RevisionList: {
            /** Items */
            items: components["schemas"]["RevisionOut"][];
        };
        /** RevisionOut */
        RevisionOut: {
            /**
             * Created At
             * Format: date-time
             */
            created_at: string;
            /** Created By */
            created_by: string | null;
            /** Format */
            format: string;
            /** N Intervals */
            n_intervals: number;
            /**
             * N Points
             * @description Points of the dataset at this revision
             */
            n_points: number;
            /** N Points Added */
            n_points_added: number;
            /** Revision */
            revision: number;
            /**
             * Sha256
             * @description sha256 of the bytes of this revision (the upload for 1)
             */
            sha256: string;
        };
        /**
         * Role
         * @description Roles in increasing order of power; each includes the rights of those before it.
         * @enum {string}
         */
        Role: "viewer" | "analyst" | "admin";
        /**
         * SatelliteSimulationJobResult
         * @description A satellite-simulation job: the answer of ``POST /orientation/simulate``.
         */
        SatelliteSimulationJobResult: {
            /**
             * @description With evolution: the full equations beside (2.8) per orbital revolution, and their deviation on each stretch between passages
             * @default null
             */
            across_resonance: components["schemas"]["AcrossResonanceOut"] | null;
            applicability: components["schemas"]["ApplicabilityOut"];
            /**
             * Averaged Deg S
             * @description Ω(t) of the exact averaged law (2.8)/(2.9), the external moment's ⟨m₁⟩ included; across resonances integrated through them (null after a singular point where it stops)
             */
            averaged_deg_s: (number | null)[];
            /** Beta Deg */
            beta_deg: number[];
            /** Beta0 Initial Deg */
            beta0_initial_deg: number;
            /**
             * Closed Form Deg S
             * @description Ω(t) of the closed form: (3.4) for the flywheel ((2.9) with cos²β₀ ≈ 1 when an external moment is given), (3.1) with the moment for the fluid damper
             */
            closed_form_deg_s: number[];
            /**
             * Damper Type
             * @description Flywheel: the damper's own equation; fluid: the moment m = Rω̈ + ω×(Rω̇)
             * @enum {string}
             */
            damper_type: "flywheel" | "fluid";
            /** Delta Deg */
            delta_deg: number[];
            /**
             * @description When the run starts below the largest resonance or reaches it: (2.8) between and through the resonances (null: the run stays above them)
             * @default null
             */
            evolution: components["schemas"]["AveragedEvolutionOut"] | null;
            /**
             * Figures
             * @description With ?figures=true: omega, orientation_error, residuals, beta0, and across_resonance when the run meets a resonance
             * @default null
             */
            figures: {
                [key: string]: {
                    [key: string]: unknown;
                };
            } | null;
            /**
             * Fitted Tau Averaged Days
             * @description τ of the same fit to the averaged law on the same samples
             */
            fitted_tau_averaged_days: number | null;
            /**
             * Fitted Tau Days
             * @description τ of the spin-decay fit (4.2) to the simulated ω₁ (every sample of the run)
             */
            fitted_tau_days: number | null;
            /**
             * Invariant Drift
             * @description max |h + E_d − W − h(0)| / max(|h(0)|, ω₀²): drift of the Jacobi integral plus the energy the damper dissipated minus the work W of the external moment, a check of the integration
             */
            invariant_drift: number | null;
            /**
             * @description discriminator enum property added by openapi-typescript
             * @enum {string}
             */
            kind: "satellite-simulation";
            /**
             * Max Relative Deviation
             * @description max |trend − averaged| / |averaged| where the trend exists (O(ε) over times ~1/ε by the averaging theorem)
             */
            max_relative_deviation: number | null;
            /** Message */
            message: string;
            /**
             * N Samples Run
             * @description Samples of the run the series were decimated from
             */
            n_samples_run: number;
            /** Nfev */
            nfev: number;
            /** Nsteps */
            nsteps: number;
            /**
             * Omega1 Deg S
             * @description ω₁ of the full solution
             */
            omega1_deg_s: number[];
            /**
             * Omega1 Trend Deg S
             * @description Slow trend of ω₁: the means over consecutive orbital revolutions, interpolated to the samples between the first and the last mid-revolution time (null within half a revolution of either end)
             */
            omega1_trend_deg_s: (number | null)[];
            /**
             * Orientation Error Deg
             * @description Angle between the symmetry axis Ox₁ and the local vertical −OX₃
             */
            orientation_error_deg: number[];
            /** P0 Initial Deg S */
            p0_initial_deg_s: number;
            /**
             * Residual Deg S
             * @description trend − averaged
             */
            residual_deg_s: (number | null)[];
            /**
             * Segments
             * @description Integration segments the run was split into
             */
            segments: number;
            /** Success */
            success: boolean;
            /** Synchronous Limit Days */
            synchronous_limit_days: number | null;
            /** T Days */
            t_days: number[];
            /**
             * Tau Exponential Days
             * @description b²/(εa), the κ₂ = 0 exponential limit of (3.4); null if κ₂ > 0
             */
            tau_exponential_days: number | null;
            /**
             * Tau Local Days
             * @description −Ω/Ω̇ of (3.3) along the averaged law, days
             */
            tau_local_days: (number | null)[];
            /** Warnings */
            warnings: string[];
        };
        /**
         * ScalingLawOut
         * @description error ≈ floor + prefactor · x^exponent, fitted over [x_min, x_max].
         */
        ScalingLawOut: {
            /**
             * Exponent
             * @description p
             */
            exponent: number;
            /**
             * Floor
             * @description Constant part (0 for a pure power law)
             */
            floor: number;
            /**
             * Prefactor
             * @description C
             */
            prefactor: number;
            /**
             * Rms Log Residual
             * @description RMS of ln(law) − ln(error) over the points: how well the law fits them
             */
            rms_log_residual: number;
            /** X Max */
            x_max: number;
            /** X Min */
            x_min: number;
        };
        /**
         * SimulateRequest
         * @description One design point: the full equations (2.14)–(2.15) beside every approximation.
         */
        SimulateRequest: {
            /**
             * A1
             * @description A₁, equatorial inertia of body 1 at t = 0, kg·m² (1e-06 to 1e+09 kg·m²)
             * @default 2.5
             */
            a1: number;
            /**
             * A2
             * @description A₂, equatorial inertia of body 2, kg·m² (1e-06 to 1e+09 kg·m²)
             * @default 2.5
             */
            a2: number;
            /**
             * Burn Time S
             * @description Burn time T, s (0.001 to 100000 s)
             * @default 25
             */
            burn_time_s: number;
            /**
             * C1
             * @description C₁, axial inertia of body 1 at t = 0, kg·m² (1e-06 to 1e+09 kg·m²)
             * @default 0.9
             */
            c1: number;
            /**
             * C2
             * @description C₂, axial inertia of body 2, kg·m² (1e-06 to 1e+09 kg·m²)
             * @default 0.3
             */
            c2: number;
            /** @description Mass and centre-of-mass offset of (2.12); none: (2.15), the paper's equations without the term */
            centre_of_mass?: components["schemas"]["CentreOfMassIn"] | null;
            /**
             * Delta A
             * @description Δ_A = A₁ − A₁(T), the change of A₁ over the burn, kg·m²; |Δ_A| < A₁ (the final inertia stays positive (4.2) and at most doubles)
             * @default 0
             */
            delta_a: number;
            /**
             * Delta C
             * @description Δ_C = C₁ − C₁(T), the change of C₁ over the burn, kg·m²; |Δ_C| < C₁ (the final inertia stays positive (4.2) and at most doubles)
             * @default 0
             */
            delta_c: number;
            /**
             * Delta0 Rad
             * @description δ(0), relative angle of body 1, rad (|angle| ≤ 2π)
             * @default 0
             */
            delta0_rad: number;
            /**
             * G0
             * @description Signed dimensionless amplitude G(0) = L₀ of (3.2), instead of transverse_rate_rad_s (|G(0)| ≤ 10)
             */
            g0?: number | null;
            /**
             * Gamma0 Rad
             * @description γ(0) of (2.14), rad (|γ| < 1.5: (2.14) is singular at |γ| = π/2)
             * @default 0.1
             */
            gamma0_rad: number;
            /**
             * M Delta N M
             * @description Constant internal torque M_δ between the bodies, N·m (0 in the paper; |M_δ| ≤ 1e+06 N·m)
             * @default 0
             */
            m_delta_n_m: number;
            /**
             * N Samples
             * @description Uniform output samples over [0, T]
             * @default 1001
             */
            n_samples: number;
            /**
             * Phi0 Rad
             * @description φ(0) of (2.14), rad (|angle| ≤ 2π)
             * @default 0
             */
            phi0_rad: number;
            /**
             * Psi0 Rad
             * @description ψ(0) of (2.14), rad (|angle| ≤ 2π)
             * @default 0.1
             */
            psi0_rad: number;
            /**
             * R0 Rad S
             * @description r₀, initial axial rate of body 2, rad/s (|rate| ≤ 10000 rad/s)
             * @default 0
             */
            r0_rad_s: number;
            /**
             * S0 Rad
             * @description s₀, initial phase F(0) of (3.2), rad (|angle| ≤ 2π)
             * @default 0
             */
            s0_rad: number;
            /**
             * Sigma0 Rad S
             * @description σ₀, initial spin of body 1 relative to body 2, rad/s (|rate| ≤ 10000 rad/s)
             * @default 20
             */
            sigma0_rad_s: number;
            /**
             * Transverse Rate Rad S
             * @description Initial transverse rate √(p₂² + q₂²) of body 2, rad/s, in the direction (p₂, q₂)(0) = ±(sin s₀, cos s₀) that transverse_rate_sign gives (0 to 10000 rad/s).
             * @default 1.1
             */
            transverse_rate_rad_s: number | null;
            /**
             * Transverse Rate Sign
             * @description Sign of the initial transverse rate: 1 gives (p₂(0), q₂(0)) = w·(sin s₀, cos s₀) and G(0) = w/ω, -1 the opposite direction and G(0) = −w/ω (w = transverse_rate_rad_s). Only with transverse_rate_rad_s; g0 carries its own sign. The paper's example gives 'L₀ = 1.1 rad/s'. L₀ is defined as the dimensionless amplitude G(0) of (3.2), but G = 1.1 would break the small-nutation assumption (3.7), and the unit is that of a rate: the preset reads it as the initial transverse rate, 1.1 rad/s. Its sign: the only rate (3.2)–(3.6) build from L₀ is ωL₀, the amplitude of p₂ = ωL₀ sin F, q₂ = ωL₀ cos F; with s₀ = 0 it is q₂(0). The preset takes the printed value with its sign as that rate, q₂(0) = ωL₀ = +1.1 rad/s (p₂(0) = 0), which is the initial state the full equations (2.15) start from; with ω = −C₁σ₀/A = −3.6 rad/s (4.7) this is G(0) = L₀ = 1.1/ω ≈ −0.306. The other sign, q₂(0) = −1.1 rad/s (G(0) ≈ +0.306), is what reading 1.1 rad/s as |ω|L₀ with L₀ > 0 gives, i.e. §3's convention 'ω > 0 for definiteness' carried into an example whose ω is negative; the text does not say. The sign decides whether the term 2L₀D/(1 + τ̄) of (4.5) (D = ψ₀ cos s₀ − γ₀ sin s₀ = 0.1 rad here) takes from ⟨θ²⟩ or adds to it: on the line Δ_A = Δ_C = 0 the full equations give ⟨θ²⟩ = 0.1356 rad² with the preset's sign and 0.2528 rad² with the other (transverse_rate_sign = -1).
             * @default 1
             * @enum {integer}
             */
            transverse_rate_sign: 1 | -1;
        };
        /**
         * SimulationOut
         * @description The full equations and every approximation on the same samples.
         */
        SimulationOut: {
            /**
             * Criterion
             * @description Δ_A/A − Δ_C/C₁ of (4.9)
             */
            criterion: number;
            /** Delta Rad */
            delta_rad: (number | null)[];
            errors: components["schemas"]["ApproximationErrorsOut"];
            /** Figures */
            figures?: {
                [key: string]: {
                    [key: string]: unknown;
                };
            } | null;
            /**
             * Final Theta Averaged Rad
             * @description θ(T) of (4.4)
             */
            final_theta_averaged_rad: number;
            /**
             * Final Theta Rad
             * @description θ(T), full equations
             */
            final_theta_rad: number | null;
            /**
             * Fresnel Case
             * @description Case 1 or 2 of (3.10)
             */
            fresnel_case: number;
            /**
             * G
             * @description Signed amplitude G = L₀ of (3.2), constant under (3.3)
             */
            g: number;
            /**
             * Gamma Approx Rad
             * @description γ of (3.10)
             */
            gamma_approx_rad: number[];
            /**
             * Gamma Averaged Rad
             * @description γ of (4.4)
             */
            gamma_averaged_rad: number[];
            /** Gamma Rad */
            gamma_rad: (number | null)[];
            /**
             * Inputs
             * @description The request as validated (defaults filled in)
             */
            inputs: {
                [key: string]: unknown;
            };
            /**
             * K
             * @description Slope A/C₁ of the line Δ_A = k·Δ_C (4.10)
             */
            k: number;
            /**
             * Kappa Rad S2
             * @description κ of (3.5)
             */
            kappa_rad_s2: number;
            /**
             * Max Theta Averaged Rad
             * @description max θ of (4.4)
             */
            max_theta_averaged_rad: number;
            /**
             * Max Theta Rad
             * @description max θ over the burn, full equations
             */
            max_theta_rad: number | null;
            /**
             * Mean Theta2
             * @description (1/T)∫θ² dt, full equations, rad²
             */
            mean_theta2: number | null;
            /**
             * Mean Theta2 Averaged
             * @description ⟨θ²⟩ of (4.5), rad²
             */
            mean_theta2_averaged: number;
            /**
             * Mean Theta2 Small Angle
             * @description (1/T)∫(γ² + ψ²) dt, rad²
             */
            mean_theta2_small_angle: number | null;
            /** Message */
            message: string;
            /**
             * Mu
             * @description μ = Δ_A/A of §4
             */
            mu: number;
            /**
             * Omega Rad S
             * @description Characteristic rate ω of (3.2)
             */
            omega_rad_s: number;
            /** P2 Rad S */
            p2_rad_s: (number | null)[];
            /** Phi Rad */
            phi_rad: (number | null)[];
            /**
             * Psi Approx Rad
             * @description ψ of (3.10)
             */
            psi_approx_rad: number[];
            /**
             * Psi Averaged Rad
             * @description ψ of (4.4)
             */
            psi_averaged_rad: number[];
            /** Psi Rad */
            psi_rad: (number | null)[];
            /** Q2 Rad S */
            q2_rad_s: (number | null)[];
            /** R2 Rad S */
            r2_rad_s: (number | null)[];
            /**
             * Region
             * @description D above the line Δ_A = k·Δ_C (4.10), where condition (4.8) holds and the nutation decreases; N below it; L on the line, within a relative tolerance: |Δ_A/A − Δ_C/C₁| ≤ 1e-09·max(|Δ_A/A|, |Δ_C/C₁|) (rounding noise cannot decide between D and N there)
             * @enum {string}
             */
            region: "D" | "N" | "L";
            /** Sigma Rad S */
            sigma_rad_s: (number | null)[];
            /**
             * Success
             * @description Whether the full integration reached T
             */
            success: boolean;
            /**
             * T Max Theta S
             * @description Time of max θ, full equations
             */
            t_max_theta_s: number | null;
            /** T S */
            t_s: number[];
            /**
             * Tau Bar
             * @description τ̄ = κT/(2ω) of §4
             */
            tau_bar: number;
            /**
             * Theta Approx Rad
             * @description √(γ² + ψ²) of the Fresnel solution (3.10)
             */
            theta_approx_rad: number[];
            /**
             * Theta Averaged Rad
             * @description √(γ² + ψ²) of the averaged solution (4.4)
             */
            theta_averaged_rad: number[];
            /**
             * Theta Rad
             * @description Exact nutation angle θ, full equations
             */
            theta_rad: (number | null)[];
            /**
             * Theta Small Angle Rad
             * @description √(γ² + ψ²) (3.8) of the full solution
             */
            theta_small_angle_rad: (number | null)[];
            /**
             * Transverse Rate Rad S
             * @description |ωG|, initial √(p₂² + q₂²)
             */
            transverse_rate_rad_s: number;
            /**
             * Warnings
             * @description Where the approximations' assumptions do not hold
             */
            warnings: string[];
        };
        /**
         * SimulationRequest
         * @description The full equations from the conical precession (2.3) at Ω(0).
         *
         *     Unlike the averaged routes, Ω(0) may lie below the largest resonance and the run may pass
         *     it: the answer then lays the full equations beside (2.8) across the resonances.
         */
        SimulationRequest: {
            /**
             * Damper
             * @description The flywheel (3.2) or the viscous-fluid cavity; the cavity's full equations need its whole tensor, damper.r_over_a_s
             */
            damper: components["schemas"]["FlywheelDamperIn"] | components["schemas"]["FluidDamperIn"];
            /**
             * Duration Days
             * @description Length of the run, days (at most 36525 days); at most the synchronous limit (the time the averaged law takes to bring |Ω| down to the largest resonance)
             */
            duration_days: number;
            /**
             * Epsilon B Over C
             * @description Small asymmetry εB/C: the moment about Ox₂ is C + εB
             * @default 0
             */
            epsilon_b_over_c: number;
            /** @description An external moment about Ox₁ beside the damper (the m₁ of (1.1), the ⟨m₁⟩ of (2.9)) */
            external_moment?: components["schemas"]["ExternalMomentIn"] | null;
            /**
             * Gamma0 Deg
             * @description Initial spin angle γ, deg (±360)
             * @default 0
             */
            gamma0_deg: number;
            /**
             * Lambda
             * @description λ = A/C, axial over equatorial moment of inertia (the theory needs 0 < λ < 1)
             */
            lambda: number;
            /**
             * N Points
             * @description Samples of every series, uniform in t (decimated from the run)
             * @default 2001
             */
            n_points: number;
            /**
             * Omega Initial Deg S
             * @description Ω at t = 0, deg/s; the conical precession (2.3) must exist there and |Ω| must lie above the largest resonance of (2.7)
             */
            omega_initial_deg_s: number;
            /**
             * Omega0 Deg S
             * @description Orbital rate ω₀, deg/s (0.067 for the paper's 90-minute orbit)
             */
            omega0_deg_s: number;
            /**
             * Rtol
             * @description Relative tolerance of DOP853
             * @default 1e-10
             */
            rtol: number;
        };
        /**
         * SingularPointOut
         * @description A point of the Ω axis that (2.8) cannot carry a solution through.
         */
        SingularPointOut: {
            /**
             * Kind
             * @enum {string}
             */
            kind: "P0 = 0" | "equilibrium at a resonance" | "existence limit";
            /** Message */
            message: string;
            /** Omega Deg S */
            omega_deg_s: number;
            resonance: components["schemas"]["ResonanceOut"] | null;
            /**
             * T Days
             * @description When it was reached (null: only approached)
             */
            t_days: number | null;
        };
        /**
         * StatelessFitRequest
         * @description The JSON upload shape plus the fit options.
         */
        StatelessFitRequest: {
            /**
             * Excluded Points
             * @description Points to leave out of the fit (outliers); each keeps its fitted value and its residual against the curve fitted without it. A fit with exclusions is a new fit: it never replaces the one without
             */
            excluded_points?: components["schemas"]["ExcludedPoint"][];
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
        /** SummaryDifferenceOut */
        SummaryDifferenceOut: {
            /** Delta Tau Mean Days */
            delta_tau_mean_days: number | null;
            /**
             * Delta Tau Mean Stderr Days
             * @description √(sd₁²/n₁ + sd₂²/n₂): the standard error of a difference of means
             */
            delta_tau_mean_stderr_days: number | null;
            /** Delta Tau Weighted Days */
            delta_tau_weighted_days: number | null;
            /** Delta Tau Weighted Stderr Days */
            delta_tau_weighted_stderr_days: number | null;
            /** Fit Id */
            fit_id: string;
        };
        /**
         * TauDifferenceOut
         * @description τ of a fit minus τ of the reference, with the uncertainty of the difference.
         */
        TauDifferenceOut: {
            /**
             * Delta Tau Ci95 Days
             * @description Δτ ± 1.960·stderr
             */
            delta_tau_ci95_days: number[] | null;
            /** Delta Tau Days */
            delta_tau_days: number | null;
            /**
             * Delta Tau Stderr Days
             * @description √(s₁² + s₂²), the two fits' standard errors taken as independent
             */
            delta_tau_stderr_days: number | null;
            /** Fit Id */
            fit_id: string;
            /**
             * P Value
             * @description Two-sided, normal: 2(1 − Φ(|z|))
             */
            p_value: number | null;
            /** Z */
            z: number | null;
        };
        /**
         * TauTrendPoint
         * @description τ of one free-motion interval, as its latest refit gave it.
         */
        TauTrendPoint: {
            /**
             * Current
             * @description Whether this is the current (last) interval
             */
            current: boolean;
            /** Interval Label */
            interval_label: string;
            /**
             * Last Measurement At
             * Format: date-time
             * @description The interval's last sample then
             */
            last_measurement_at: string;
            /** N Points */
            n_points: number;
            /** Tau Ci95 Days */
            tau_ci95_days: (number | null)[];
            /** Tau Days */
            tau_days: number | null;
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
        /** WatchList */
        WatchList: {
            /**
             * Alert Horizon Days
             * @description The horizon of the due-soon status, days
             */
            alert_horizon_days: number;
            /**
             * Computed At
             * Format: date-time
             * @description The time the days to the re-spin count from
             */
            computed_at: string;
            /**
             * Items
             * @description Every watched dataset, by name
             */
            items: components["schemas"]["WatchSummary"][];
        };
        /** WatchOut */
        WatchOut: {
            /**
             * Created At
             * Format: date-time
             */
            created_at: string;
            /** Dataset Id */
            dataset_id: string;
            /**
             * History
             * @description Every refit, oldest first: τ of successive intervals over time
             */
            history: components["schemas"]["ForecastOut"][];
            latest: components["schemas"]["ForecastOut"] | null;
            /** Name */
            name: string;
            options: components["schemas"]["WatchRequest"];
        };
        /**
         * WatchRefitJobResult
         * @description A watch refit (queued by an append): the forecast of one dataset's current interval.
         */
        WatchRefitJobResult: {
            /** Dataset Id */
            dataset_id: string;
            /**
             * @description discriminator enum property added by openapi-typescript
             * @enum {string}
             */
            kind: "watch-refit";
            /** N Points */
            n_points: number;
            /** Reason */
            reason: string | null;
            /** Respin Due After Last Days */
            respin_due_after_last_days: number | null;
            /** Revision */
            revision: number;
            /**
             * Stored
             * @description Whether the forecast was stored; reason says why not
             */
            stored: boolean;
            /** Tau Days */
            tau_days: number | null;
            /** Warnings */
            warnings: string[];
        };
        /**
         * WatchRequest
         * @description The fit options of the refits, the re-spin threshold (``threshold_deg_s``; null: the
         *     applicability domain's lower bound), the confidence and the horizon of the forecast.
         */
        WatchRequest: {
            /**
             * Confidence
             * @description Probability that |Ω| is still above the threshold at the due time; also the content of the prediction interval of the crossing
             * @default 0.95
             */
            confidence: number;
            /**
             * Excluded Points
             * @description Points to leave out of the fit (outliers); each keeps its fitted value and its residual against the curve fitted without it. A fit with exclusions is a new fit: it never replaces the one without
             */
            excluded_points?: components["schemas"]["ExcludedPoint"][];
            /**
             * Horizon Days
             * @description How far ahead the re-spin plan looks, days
             * @default 30
             */
            horizon_days: number;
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
        /**
         * WatchSummary
         * @description A watched dataset as the Watch view shows it, at the time of the answer.
         */
        WatchSummary: {
            /** Dataset Id */
            dataset_id: string;
            latest: components["schemas"]["ForecastOut"] | null;
            /** N Refits */
            n_refits: number;
            /** Name */
            name: string;
            /**
             * Respin Due In Days
             * @description Days from now to the due time at the watch's confidence (negative: overdue)
             */
            respin_due_in_days: number | null;
            /**
             * Respin Interval In Days
             * @description Days from now to the ends of the prediction interval of the crossing
             */
            respin_interval_in_days: (number | null)[];
            /**
             * Status
             * @description overdue: the re-spin is due already; due-soon: within 48 h (the shipped alert's horizon); ok: later; no-forecast: no refit gave a due time
             * @enum {string}
             */
            status: "ok" | "due-soon" | "overdue" | "no-forecast";
            /**
             * Tau Trend
             * @description τ of each interval the watch refitted, oldest first (its latest refit)
             */
            tau_trend: components["schemas"]["TauTrendPoint"][];
            /**
             * Tau Trend Figure
             * @description Plotly figure JSON of tau_trend (a small chart), with ?figures=true
             */
            tau_trend_figure?: {
                [key: string]: unknown;
            } | null;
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
    list_analyses: {
        parameters: {
            query?: {
                /** @description List the succeeded jobs too (kind `job:<job kind>`) */
                jobs?: boolean;
                kind?: ("orientation-simulation" | "decay-law" | "coaxial-simulation" | "design-map") | ("job:design-map" | "job:satellite-simulation" | "job:monte-carlo" | "job:refit") | null;
                limit?: number;
                /** @description Items to skip (0 to 1,000,000,000) */
                offset?: number;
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
                    /**
                     * @example {
                     *       "items": [
                     *         {
                     *           "created_at": "2026-12-18T17:01:52.585193Z",
                     *           "created_by": "initial-admin",
                     *           "id": "6b46cf7d43f147dcbeab8ea48f7c5223",
                     *           "job_id": "6b46cf7d43f147dcbeab8ea48f7c5223",
                     *           "kind": "job:design-map",
                     *           "links": {
                     *             "api": "/api/v1/jobs/6b46cf7d43f147dcbeab8ea48f7c5223",
                     *             "dashboard": "#/design-space/job/6b46cf7d43f147dcbeab8ea48f7c5223",
                     *             "report": "/api/v1/jobs/6b46cf7d43f147dcbeab8ea48f7c5223/report.html"
                     *           },
                     *           "name": "design-map job",
                     *           "spinlab_version": null
                     *         },
                     *         {
                     *           "created_at": "2026-12-18T17:00:16.708228Z",
                     *           "created_by": "initial-admin",
                     *           "id": "ff98936ddbc44bf788312e3353c6769a",
                     *           "job_id": null,
                     *           "kind": "decay-law",
                     *           "links": {
                     *             "api": "/api/v1/analyses/ff98936ddbc44bf788312e3353c6769a",
                     *             "dashboard": "#/orientation/ff98936ddbc44bf788312e3353c6769a",
                     *             "report": "/api/v1/analyses/ff98936ddbc44bf788312e3353c6769a/report.html"
                     *           },
                     *           "name": "fluid damper, 10 days",
                     *           "spinlab_version": "0.1.0"
                     *         },
                     *         {
                     *           "created_at": "2026-12-18T17:00:09.024734Z",
                     *           "created_by": "initial-admin",
                     *           "id": "96c626b081034144b9bf04879fa12aaf",
                     *           "job_id": "96c626b081034144b9bf04879fa12aaf",
                     *           "kind": "job:design-map",
                     *           "links": {
                     *             "api": "/api/v1/jobs/96c626b081034144b9bf04879fa12aaf",
                     *             "dashboard": "#/design-space/job/96c626b081034144b9bf04879fa12aaf",
                     *             "report": "/api/v1/jobs/96c626b081034144b9bf04879fa12aaf/report.html"
                     *           },
                     *           "name": "design-map job",
                     *           "spinlab_version": null
                     *         }
                     *       ],
                     *       "total": 3
                     *     }
                     */
                    "application/json": components["schemas"]["AnalysisList"];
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    create_analysis: {
        parameters: {
            query?: {
                /** @description Answer with the plotly figures too (they are not stored) */
                figures?: boolean;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "inputs": {
                 *         "damper": {
                 *           "r22_plus_r33_over_a": 1.7,
                 *           "type": "fluid"
                 *         },
                 *         "duration_days": 10,
                 *         "lambda": 0.056,
                 *         "n_points": 11,
                 *         "omega0_deg_s": 0.067,
                 *         "omega_initial_deg_s": 0.45
                 *       },
                 *       "kind": "decay-law",
                 *       "name": "fluid damper, 10 days"
                 *     }
                 */
                "application/json": components["schemas"]["AnalysisCreate"];
            };
        };
        responses: {
            /** @description Successful Response */
            201: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "created_at": "2026-12-18T17:00:16.708228Z",
                     *       "created_by": "initial-admin",
                     *       "id": "ff98936ddbc44bf788312e3353c6769a",
                     *       "inputs": {
                     *         "damper": {
                     *           "r22_plus_r33_over_a": 1.7,
                     *           "r_over_a_s": null,
                     *           "type": "fluid"
                     *         },
                     *         "duration_days": 10,
                     *         "external_moment": null,
                     *         "lambda": 0.056,
                     *         "law": "exact-average",
                     *         "n_points": 11,
                     *         "omega0_deg_s": 0.067,
                     *         "omega_initial_deg_s": 0.45
                     *       },
                     *       "kind": "decay-law",
                     *       "name": "fluid damper, 10 days",
                     *       "result": {
                     *         "applicability": {
                     *           "cos2_min": 0.99,
                     *           "existence_limit_deg_s": 4.584714285714285,
                     *           "is_empty": false,
                     *           "limited_by": {
                     *             "max": "cos²β₀ ≥ 0.99",
                     *             "min": "resonance l=1 (2.7)"
                     *           },
                     *           "omega_max_deg_s": 0.45847142857142875,
                     *           "omega_max_over_omega0": 6.842857142857145,
                     *           "omega_min_deg_s": 0.13323223427420655,
                     *           "omega_min_over_omega0": 1.9885408100627844,
                     *           "p0_at_min_deg_s": 0.13128520788606574,
                     *           "resonances": [
                     *             {
                     *               "beta0_deg": 0.17874295088878125,
                     *               "condition": "(2.7)",
                     *               "kind": "natural frequency",
                     *               "l": 8,
                     *               "m": null,
                     *               "omega_deg_s": 0.014302694511499242,
                     *               "omega_over_omega0": 0.21347305241043643,
                     *               "p0_deg_s": 0.014093678099013867
                     *             },
                     *             {
                     *               "beta0_deg": 0.2042767385135567,
                     *               "condition": "(2.7)",
                     *               "kind": "natural frequency",
                     *               "l": 7,
                     *               "m": null,
                     *               "omega_deg_s": 0.016345854880092114,
                     *               "omega_over_omega0": 0.24396798328495695,
                     *               "p0_deg_s": 0.016106980174119996
                     *             },
                     *             {
                     *               "beta0_deg": 0.20792615732971165,
                     *               "condition": "(2.7)",
                     *               "kind": "natural frequency",
                     *               "l": 8,
                     *               "m": null,
                     *               "omega_deg_s": 0.016637873497723783,
                     *               "omega_over_omega0": 0.24832647011528033,
                     *               "p0_deg_s": 0.01639473129629567
                     *             },
                     *             {
                     *               "beta0_deg": 0.23763118208591044,
                     *               "condition": "(2.7)",
                     *               "kind": "natural frequency",
                     *               "l": 7,
                     *               "m": null,
                     *               "omega_deg_s": 0.01901480285481749,
                     *               "omega_over_omega0": 0.28380302768384313,
                     *               "p0_deg_s": 0.018736924733765876
                     *             }
                     *           ],
                     *           "warnings": []
                     *         },
                     *         "damper_type": "fluid",
                     *         "evolution": null,
                     *         "fluid": {
                     *           "eps_alpha_per_s": 0.000001145327666150148,
                     *           "tau_days": 10.105469741230156
                     *         },
                     *         "flywheel": null,
                     *         "law": "exact-average",
                     *         "message": "closed form",
                     *         "omega_deg_s": [
                     *           0.44999999999999996,
                     *           0.4079550277326392,
                     *           0.36978138668921423,
                     *           0.3351372179118301
                     *         ],
                     *         "success": true,
                     *         "synchronous_limit_days": 12.344556017408411,
                     *         "t_days": [
                     *           0,
                     *           1,
                     *           2,
                     *           3
                     *         ],
                     *         "tau_days_local": [
                     *           10.203771479852046,
                     *           10.186120571010893,
                     *           10.171639032185839,
                     *           10.15975777617637
                     *         ],
                     *         "warnings": []
                     *       },
                     *       "spinlab_version": "0.1.0"
                     *     }
                     */
                    "application/json": components["schemas"]["AnalysisOut"];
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    get_analysis: {
        parameters: {
            query?: {
                /** @description Include plotly figure JSON */
                figures?: boolean;
            };
            header?: never;
            path: {
                analysis_id: string;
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
                    /**
                     * @example {
                     *       "created_at": "2026-12-18T17:00:16.708228Z",
                     *       "created_by": "initial-admin",
                     *       "id": "ff98936ddbc44bf788312e3353c6769a",
                     *       "inputs": {
                     *         "damper": {
                     *           "r22_plus_r33_over_a": 1.7,
                     *           "r_over_a_s": null,
                     *           "type": "fluid"
                     *         },
                     *         "duration_days": 10,
                     *         "external_moment": null,
                     *         "lambda": 0.056,
                     *         "law": "exact-average",
                     *         "n_points": 11,
                     *         "omega0_deg_s": 0.067,
                     *         "omega_initial_deg_s": 0.45
                     *       },
                     *       "kind": "decay-law",
                     *       "name": "fluid damper, 10 days",
                     *       "result": {
                     *         "applicability": {
                     *           "cos2_min": 0.99,
                     *           "existence_limit_deg_s": 4.584714285714285,
                     *           "is_empty": false,
                     *           "limited_by": {
                     *             "max": "cos²β₀ ≥ 0.99",
                     *             "min": "resonance l=1 (2.7)"
                     *           },
                     *           "omega_max_deg_s": 0.45847142857142875,
                     *           "omega_max_over_omega0": 6.842857142857145,
                     *           "omega_min_deg_s": 0.13323223427420655,
                     *           "omega_min_over_omega0": 1.9885408100627844,
                     *           "p0_at_min_deg_s": 0.13128520788606574,
                     *           "resonances": [
                     *             {
                     *               "beta0_deg": 0.17874295088878125,
                     *               "condition": "(2.7)",
                     *               "kind": "natural frequency",
                     *               "l": 8,
                     *               "m": null,
                     *               "omega_deg_s": 0.014302694511499242,
                     *               "omega_over_omega0": 0.21347305241043643,
                     *               "p0_deg_s": 0.014093678099013867
                     *             },
                     *             {
                     *               "beta0_deg": 0.2042767385135567,
                     *               "condition": "(2.7)",
                     *               "kind": "natural frequency",
                     *               "l": 7,
                     *               "m": null,
                     *               "omega_deg_s": 0.016345854880092114,
                     *               "omega_over_omega0": 0.24396798328495695,
                     *               "p0_deg_s": 0.016106980174119996
                     *             },
                     *             {
                     *               "beta0_deg": 0.20792615732971165,
                     *               "condition": "(2.7)",
                     *               "kind": "natural frequency",
                     *               "l": 8,
                     *               "m": null,
                     *               "omega_deg_s": 0.016637873497723783,
                     *               "omega_over_omega0": 0.24832647011528033,
                     *               "p0_deg_s": 0.01639473129629567
                     *             },
                     *             {
                     *               "beta0_deg": 0.23763118208591044,
                     *               "condition": "(2.7)",
                     *               "kind": "natural frequency",
                     *               "l": 7,
                     *               "m": null,
                     *               "omega_deg_s": 0.01901480285481749,
                     *               "omega_over_omega0": 0.28380302768384313,
                     *               "p0_deg_s": 0.018736924733765876
                     *             }
                     *           ],
                     *           "warnings": []
                     *         },
                     *         "damper_type": "fluid",
                     *         "evolution": null,
                     *         "fluid": {
                     *           "eps_alpha_per_s": 0.000001145327666150148,
                     *           "tau_days": 10.105469741230156
                     *         },
                     *         "flywheel": null,
                     *         "law": "exact-average",
                     *         "message": "closed form",
                     *         "omega_deg_s": [
                     *           0.44999999999999996,
                     *           0.4079550277326392,
                     *           0.36978138668921423,
                     *           0.3351372179118301
                     *         ],
                     *         "success": true,
                     *         "synchronous_limit_days": 12.344556017408411,
                     *         "t_days": [
                     *           0,
                     *           1,
                     *           2,
                     *           3
                     *         ],
                     *         "tau_days_local": [
                     *           10.203771479852046,
                     *           10.186120571010893,
                     *           10.171639032185839,
                     *           10.15975777617637
                     *         ],
                     *         "warnings": []
                     *       },
                     *       "spinlab_version": "0.1.0"
                     *     }
                     */
                    "application/json": components["schemas"]["AnalysisOut"];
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    delete_analysis: {
        parameters: {
            query?: never;
            header?: never;
            path: {
                analysis_id: string;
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    get_analysis_report: {
        parameters: {
            query?: {
                /** @description Send as an attachment */
                download?: boolean;
            };
            header?: never;
            path: {
                analysis_id: string;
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
                    /**
                     * @example <!DOCTYPE html>
                     *     <html lang="en"><head><meta charset="utf-8">
                     *     <meta http-equiv="Content-Security-Policy" content="default-src &#x27;none&#x27;; script-src &#x27;sha256-O24V1F27f8pb0glCkelh3cVHLNiHAJ5gCaVtq2aNch8=&#x27; &#x27;sha256-UxTkytnMHTKo4ojIRwXFeUJSPZF08UoTLj8Ep3ziNus=&#x27;; style-src &#x27;u
                     */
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    approximation_errors: {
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
                /**
                 * @example {
                 *       "n_samples": 201,
                 *       "parameter": "g",
                 *       "values": [
                 *         0.02,
                 *         0.04,
                 *         0.08
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["ApproximationErrorsRequest"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "closed_forms": [
                     *         {
                     *           "at_solver_accuracy": true,
                     *           "error_of": "largest |Δ(p₂, q₂)| over [0, T], relative to |ωG|",
                     *           "fitted_law": null,
                     *           "floored_law": {
                     *             "exponent": -0.5975101645861343,
                     *             "floor": 7.279054231248414e-10,
                     *             "prefactor": 5.987261120365058e-11,
                     *             "rms_log_residual": 1.6433073372809044e-9,
                     *             "x_max": 0.08,
                     *             "x_min": 0.02
                     *           },
                     *           "label": "transverse rates with the exact phase (3.4)",
                     *           "name": "exact_phase_3_4",
                     *           "power_law": {
                     *             "exponent": -0.21628769739027587,
                     *             "floor": 0,
                     *             "prefactor": 5.745689069532305e-10,
                     *             "rms_log_residual": 0.009266372005609105,
                     *             "x_max": 0.08,
                     *             "x_min": 0.02
                     *           },
                     *           "relative_errors": [
                     *             1.3478887993929952e-9,
                     *             1.1376484456209e-9,
                     *             9.987019439882069e-10
                     *           ],
                     *           "theory_exponent": null,
                     *           "theory_reason": null,
                     *           "theory_with_floor": false
                     *         },
                     *         {
                     *           "at_solver_accuracy": true,
                     *           "error_of": "largest |Δ(p₂, q₂)| over [0, T], relative to |ωG|",
                     *           "fitted_law": null,
                     *           "floored_law": {
                     *             "exponent": -0.5975101645861343,
                     *             "floor": 7.279054231248414e-10,
                     *             "prefactor": 5.987261120365058e-11,
                     *             "rms_log_residual": 1.6433073372809044e-9,
                     *             "x_max": 0.08,
                     *             "x_min": 0.02
                     *           },
                     *           "label": "transverse rates with the truncated phase (3.6)",
                     *           "name": "truncated_rates_3_6",
                     *           "power_law": {
                     *             "exponent": -0.21628769739027587,
                     *             "floor": 0,
                     *             "prefactor": 5.745689069532305e-10,
                     *             "rms_log_residual": 0.009266372005609105,
                     *             "x_max": 0.08,
                     *             "x_min": 0.02
                     *           },
                     *           "relative_errors": [
                     *             1.3478887993929952e-9,
                     *             1.1376484456209e-9,
                     *             9.987019439882069e-10
                     *           ],
                     *           "theory_exponent": null,
                     *           "theory_reason": null,
                     *           "theory_with_floor": false
                     *         },
                     *         {
                     *           "at_solver_accuracy": false,
                     *           "error_of": "largest |Δθ| over [0, T], relative to max θ",
                     *           "fitted_law": "power",
                     *           "floored_law": {
                     *             "exponent": 1.9985917042176913,
                     *             "floor": 0,
                     *             "prefactor": 0.11484729120241553,
                     *             "rms_log_residual": 0.00023341369904317062,
                     *             "x_max": 0.08,
                     *             "x_min": 0.02
                     *           },
                     *           "label": "small-angle angle √(γ² + ψ²) (3.8)",
                     *           "name": "small_angle_3_8",
                     *           "power_law": {
                     *             "exponent": 1.9985917042176913,
                     *             "floor": 0,
                     *             "prefactor": 0.11484729120241553,
                     *             "rms_log_residual": 0.00023341369904317062,
                     *             "x_max": 0.08,
                     *             "x_min": 0.02
                     *           },
                     *           "relative_errors": [
                     *             0.000046185082140203106,
                     *             0.0001846514877948521,
                     *             0.0007375200381995097
                     *           ],
                     *           "theory_exponent": 2,
                     *           "theory_reason": "θ − √(γ² + ψ²) = O(θ³)",
                     *           "theory_with_floor": false
                     *         },
                     *         {
                     *           "at_solver_accuracy": false,
                     *           "error_of": "largest |Δθ| over [0, T], relative to max θ",
                     *           "fitted_law": "power",
                     *           "floored_law": {
                     *             "exponent": 1.9933293260163465,
                     *             "floor": 0,
                     *             "prefactor": 18.347901677407872,
                     *             "rms_log_residual": 0.0020557582086287197,
                     *             "x_max": 0.08,
                     *             "x_min": 0.02
                     *           },
                     *           "label": "Fresnel-integral angles (3.10)",
                     *           "name": "fresnel_angles_3_10",
                     *           "power_law": {
                     *             "exponent": 1.9933293260163465,
                     *             "floor": 0,
                     *             "prefactor": 18.347901677407872,
                     *             "rms_log_residual": 0.0020557582086287197,
                     *             "x_max": 0.08,
                     *             "x_min": 0.02
                     *           },
                     *           "relative_errors": [
                     *             0.007522260382679458,
                     *             0.03008113405188635,
                     *             0.11924830074037004
                     *           ],
                     *           "theory_exponent": 2,
                     *           "theory_reason": "nutation at |ω|√(1 + G²) against the model's |ω|: phase lag ½G²|ω|t",
                     *           "theory_with_floor": false
                     *         }
                     *       ],
                     *       "inputs": {
                     *         "base": {
                     *           "a1": 2.5,
                     *           "a2": 2.5,
                     *           "burn_time_s": 25,
                     *           "c1": 0.9,
                     *           "c2": 0.3,
                     *           "centre_of_mass": null,
                     *           "delta0_rad": 0,
                     *           "delta_a": 0,
                     *           "delta_c": 0,
                     *           "g0": null,
                     *           "gamma0_rad": 0.1,
                     *           "m_delta_n_m": 0,
                     *           "phi0_rad": 0,
                     *           "psi0_rad": 0.1,
                     *           "r0_rad_s": 0,
                     *           "s0_rad": 0,
                     *           "sigma0_rad_s": 20,
                     *           "transverse_rate_rad_s": 1.1,
                     *           "transverse_rate_sign": 1
                     *         },
                     *         "n_samples": 201,
                     *         "parameter": "g",
                     *         "values": [
                     *           0.02,
                     *           0.04,
                     *           0.08
                     *         ]
                     *       },
                     *       "mean_theta2_bound": [
                     *         0.021318208913932532,
                     *         0.021318208913932532,
                     *         0.021318208913932532
                     *       ],
                     *       "message": "every full integration reached T",
                     *       "parameter": "g",
                     *       "parameter_label": "|G|, amplitude of (3.2)",
                     *       "success": true,
                     *       "values": [
                     *         0.02,
                     *         0.04,
                     *         0.08
                     *       ],
                     *       "warnings": []
                     *     }
                     */
                    "application/json": components["schemas"]["ApproximationErrorScanOut"];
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    approximation_errors_report: {
        parameters: {
            query?: {
                /** @description Send as an attachment */
                download?: boolean;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "n_samples": 201,
                 *       "parameter": "g",
                 *       "values": [
                 *         0.02,
                 *         0.04,
                 *         0.08
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["ApproximationErrorsRequest"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example <!DOCTYPE html>
                     *     <html lang="en"><head><meta charset="utf-8">
                     *     <meta http-equiv="Content-Security-Policy" content="default-src &#x27;none&#x27;; script-src &#x27;sha256-O24V1F27f8pb0glCkelh3cVHLNiHAJ5gCaVtq2aNch8=&#x27; &#x27;sha256-UxTkytnMHTKo4ojIRwXFeUJSPZF08UoTLj8Ep3ziNus=&#x27;; style-src &#x27;u
                     */
                    "text/html": string;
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    coaxial_curves: {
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
                /**
                 * @example {
                 *       "candidates": [
                 *         {
                 *           "delta_a": 0,
                 *           "delta_c": 0,
                 *           "label": "A"
                 *         }
                 *       ],
                 *       "n_samples": 51
                 *     }
                 */
                "application/json": components["schemas"]["CurvesRequest"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "curves": [
                     *         {
                     *           "criterion": 0,
                     *           "delta_a": 0,
                     *           "delta_c": 0,
                     *           "label": "A",
                     *           "rank": null,
                     *           "reference": false,
                     *           "region": "L",
                     *           "success": true,
                     *           "t_s": [
                     *             0,
                     *             0.5,
                     *             1,
                     *             1.5
                     *           ],
                     *           "theta_approx_rad": [
                     *             0.1414213562373095,
                     *             0.4833949780146083,
                     *             0.48085624108587793,
                     *             0.1366176865202404
                     *           ],
                     *           "theta_averaged_rad": [
                     *             0.1414213562373095,
                     *             0.4833949780146083,
                     *             0.4808562410858778,
                     *             0.1366176865202404
                     *           ],
                     *           "theta_rad": [
                     *             0.1413032986961242,
                     *             0.4769290953806466,
                     *             0.4410281560339862,
                     *             0.08728520519880721
                     *           ],
                     *           "theta_small_angle_rad": [
                     *             0.1414213562373095,
                     *             0.48146906093438274,
                     *             0.4415507772029569,
                     *             0.0873068919548057
                     *           ]
                     *         },
                     *         {
                     *           "criterion": 0,
                     *           "delta_a": 0,
                     *           "delta_c": 0,
                     *           "label": "constant inertia",
                     *           "rank": null,
                     *           "reference": true,
                     *           "region": "L",
                     *           "success": true,
                     *           "t_s": [
                     *             0,
                     *             0.5,
                     *             1,
                     *             1.5
                     *           ],
                     *           "theta_approx_rad": [
                     *             0.1414213562373095,
                     *             0.4833949780146083,
                     *             0.48085624108587793,
                     *             0.1366176865202404
                     *           ],
                     *           "theta_averaged_rad": [
                     *             0.1414213562373095,
                     *             0.4833949780146083,
                     *             0.4808562410858778,
                     *             0.1366176865202404
                     *           ],
                     *           "theta_rad": [
                     *             0.1413032986961242,
                     *             0.4769290953806466,
                     *             0.4410281560339862,
                     *             0.08728520519880721
                     *           ],
                     *           "theta_small_angle_rad": [
                     *             0.1414213562373095,
                     *             0.48146906093438274,
                     *             0.4415507772029569,
                     *             0.0873068919548057
                     *           ]
                     *         }
                     *       ],
                     *       "inputs": {
                     *         "base": {
                     *           "a1": 2.5,
                     *           "a2": 2.5,
                     *           "burn_time_s": 25,
                     *           "c1": 0.9,
                     *           "c2": 0.3,
                     *           "centre_of_mass": null,
                     *           "delta0_rad": 0,
                     *           "delta_a": 0,
                     *           "delta_c": 0,
                     *           "g0": null,
                     *           "gamma0_rad": 0.1,
                     *           "m_delta_n_m": 0,
                     *           "phi0_rad": 0,
                     *           "psi0_rad": 0.1,
                     *           "r0_rad_s": 0,
                     *           "s0_rad": 0,
                     *           "sigma0_rad_s": 20,
                     *           "transverse_rate_rad_s": 1.1,
                     *           "transverse_rate_sign": 1
                     *         },
                     *         "candidates": [
                     *           {
                     *             "delta_a": 0,
                     *             "delta_c": 0,
                     *             "label": "A",
                     *             "rank": null
                     *           }
                     *         ],
                     *         "include_reference": true,
                     *         "n_samples": 51
                     *       }
                     *     }
                     */
                    "application/json": components["schemas"]["CurvesOut"];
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    compute_design_map: {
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
                /**
                 * @example {
                 *       "n_a": 4,
                 *       "n_c": 3
                 *     }
                 */
                "application/json": components["schemas"]["DesignMapRequest"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "candidates": [],
                     *       "constant_inertia": {
                     *         "metric_averaged": 0.14561728395061732,
                     *         "metric_full": 0.1356110419494555
                     *       },
                     *       "curves": null,
                     *       "grid": {
                     *         "criterion": [
                     *           [
                     *             0,
                     *             -0.16666666666666666,
                     *             -0.3333333333333333
                     *           ],
                     *           [
                     *             0.06666666666666667,
                     *             -0.09999999999999999,
                     *             -0.26666666666666666
                     *           ],
                     *           [
                     *             0.13333333333333333,
                     *             -0.033333333333333326,
                     *             -0.19999999999999998
                     *           ],
                     *           [
                     *             0.2,
                     *             0.033333333333333354,
                     *             -0.1333333333333333
                     *           ]
                     *         ],
                     *         "delta_a": [
                     *           0,
                     *           0.3333333333333333,
                     *           0.6666666666666666,
                     *           1
                     *         ],
                     *         "delta_c": [
                     *           0,
                     *           0.15,
                     *           0.3
                     *         ],
                     *         "metric_averaged": [
                     *           [
                     *             0.14561728395061732,
                     *             0.1595505145977736,
                     *             0.1755555555555556
                     *           ],
                     *           [
                     *             0.1405470452984563,
                     *             0.15374891437569504,
                     *             0.16888038548752837
                     *           ],
                     *           [
                     *             0.1357359232281189,
                     *             0.1482552236580907,
                     *             0.16257378338634115
                     *           ],
                     *           [
                     *             0.13116710058509,
                     *             0.143048668503214,
                     *             0.15660985599154448
                     *           ]
                     *         ],
                     *         "metric_full": [
                     *           [
                     *             0.1356110419494555,
                     *             0.1530878530091049,
                     *             0.1779911701184977
                     *           ],
                     *           [
                     *             0.1309574645061002,
                     *             0.1440897960137451,
                     *             0.16472940433977631
                     *           ],
                     *           [
                     *             0.12517437453930746,
                     *             0.1405655006814974,
                     *             0.15956712612178994
                     *           ],
                     *           [
                     *             0.12134126312739602,
                     *             0.13185176645991883,
                     *             0.15083297799653586
                     *           ]
                     *         ],
                     *         "region": [
                     *           [
                     *             "L",
                     *             "N",
                     *             "N"
                     *           ],
                     *           [
                     *             "D",
                     *             "N",
                     *             "N"
                     *           ],
                     *           [
                     *             "D",
                     *             "N",
                     *             "N"
                     *           ],
                     *           [
                     *             "D",
                     *             "D",
                     *             "N"
                     *           ]
                     *         ]
                     *       },
                     *       "inputs": {
                     *         "base": {
                     *           "a1": 2.5,
                     *           "a2": 2.5,
                     *           "burn_time_s": 25,
                     *           "c1": 0.9,
                     *           "c2": 0.3,
                     *           "centre_of_mass": null,
                     *           "delta0_rad": 0,
                     *           "delta_a": 0,
                     *           "delta_c": 0,
                     *           "g0": null,
                     *           "gamma0_rad": 0.1,
                     *           "m_delta_n_m": 0,
                     *           "phi0_rad": 0,
                     *           "psi0_rad": 0.1,
                     *           "r0_rad_s": 0,
                     *           "s0_rad": 0,
                     *           "sigma0_rad_s": 20,
                     *           "transverse_rate_rad_s": 1.1,
                     *           "transverse_rate_sign": 1
                     *         },
                     *         "candidates": [],
                     *         "curve_labels": [],
                     *         "curve_samples": 501,
                     *         "delta_a_range": [
                     *           0,
                     *           1
                     *         ],
                     *         "delta_c_range": [
                     *           0,
                     *           0.3
                     *         ],
                     *         "metric": "mean_theta2",
                     *         "n_a": 4,
                     *         "n_c": 3
                     *       },
                     *       "k": 5.555555555555555,
                     *       "line": {
                     *         "delta_a": [
                     *           0,
                     *           1.6666666666666665
                     *         ],
                     *         "delta_c": [
                     *           0,
                     *           0.3
                     *         ]
                     *       },
                     *       "message": "ok",
                     *       "metric": "mean_theta2",
                     *       "metric_unit": "rad²",
                     *       "n_failed_cells": 0,
                     *       "success": true
                     *     }
                     */
                    "application/json": components["schemas"]["DesignMapOut"];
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    design_map_report: {
        parameters: {
            query?: {
                /** @description Send as an attachment */
                download?: boolean;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "n_a": 4,
                 *       "n_c": 3
                 *     }
                 */
                "application/json": components["schemas"]["DesignMapRequest"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example <!DOCTYPE html>
                     *     <html lang="en"><head><meta charset="utf-8">
                     *     <meta http-equiv="Content-Security-Policy" content="default-src &#x27;none&#x27;; script-src &#x27;sha256-O24V1F27f8pb0glCkelh3cVHLNiHAJ5gCaVtq2aNch8=&#x27; &#x27;sha256-UxTkytnMHTKo4ojIRwXFeUJSPZF08UoTLj8Ep3ziNus=&#x27;; style-src &#x27;u
                     */
                    "text/html": string;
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    get_coaxial_preset: {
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
                    /**
                     * @example {
                     *       "candidates": [
                     *         {
                     *           "delta_a": 0.2,
                     *           "delta_c": 0.06,
                     *           "label": "B"
                     *         },
                     *         {
                     *           "delta_a": 0.7,
                     *           "delta_c": 0.04,
                     *           "label": "E"
                     *         },
                     *         {
                     *           "delta_a": 0.3,
                     *           "delta_c": 0.25,
                     *           "label": "A"
                     *         },
                     *         {
                     *           "delta_a": 0.9,
                     *           "delta_c": 0.02,
                     *           "label": "G"
                     *         }
                     *       ],
                     *       "delta_a_range": [
                     *         0,
                     *         1
                     *       ],
                     *       "delta_c_range": [
                     *         0,
                     *         0.3
                     *       ],
                     *       "inputs": {
                     *         "a1": 2.5,
                     *         "a2": 2.5,
                     *         "burn_time_s": 25,
                     *         "c1": 0.9,
                     *         "c2": 0.3,
                     *         "centre_of_mass": null,
                     *         "delta0_rad": 0,
                     *         "delta_a": 0,
                     *         "delta_c": 0,
                     *         "g0": null,
                     *         "gamma0_rad": 0.1,
                     *         "m_delta_n_m": 0,
                     *         "phi0_rad": 0,
                     *         "psi0_rad": 0.1,
                     *         "r0_rad_s": 0,
                     *         "s0_rad": 0,
                     *         "sigma0_rad_s": 20,
                     *         "transverse_rate_rad_s": 1.1,
                     *         "transverse_rate_sign": 1
                     *       },
                     *       "metric": "mean_theta2",
                     *       "n_a": 64,
                     *       "n_c": 64,
                     *       "notes": [
                     *         "A₁ = A₂ = 2.5 kg·m², C₁ = 0.9 kg·m², C₂ = 0.3 kg·m², γ₀ = ψ₀ = 0.1 rad, r₀ = 0, σ₀ = 20 rad/s, s₀ = 0, T = 25 s (§4 of the coaxial paper).",
                     *         "The paper's example gives 'L₀ = 1.1 rad/s'. L₀ is defined as the dimensionless amplitude G(0) of (3.2), but G = 1.1 would break the small-nutation assumption (3.7), and the unit is that of a rate: the preset reads it as the initial transverse rate, 1.1 rad/s. Its sign: the only rate (3.2)–(3.6) build from L₀ is ωL₀, the amplitude of p₂ = ωL₀ sin F, q₂ = ωL₀ cos F; with s₀ = 0 it is q₂(0). The preset takes the printed value with its sign as that rate, q₂(0) = ωL₀ = +1.1 rad/s (p₂(0) = 0), which is the initial state the full equations (2.15) start from; with ω = −C₁σ₀/A = −3.6 rad/s (4.7) this is G(0) = L₀ = 1.1/ω ≈ −0.306. The other sign, q₂(0) = −1.1 rad/s (G(0) ≈ +0.306), is what reading 1.1 rad/s as |ω|L₀ with L₀ > 0 gives, i.e. §3's convention 'ω > 0 for definiteness' carried into an example whose ω is negative; the text does not say. The sign decides whether the term 2L₀D/(1 + τ̄) of (4.5) (D = ψ₀ cos s₀ − γ₀ sin s₀ = 0.1 rad here) takes from ⟨θ²⟩ or adds to it: on the line Δ_A = Δ_C = 0 the full equations give ⟨θ²⟩ = 0.1356 rad² with the preset's sign and 0.2528 rad² with the other (transverse_rate_sign = -1).",
                     *         "The candidates are illustrative: the coordinates of the points of Fig. 3 are not in the text. They are ranked by Δ_A/A − Δ_C/C₁ (4.9), not by their order here."
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["PresetOut"];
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    simulate_coaxial: {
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
                /**
                 * @example {
                 *       "n_samples": 51
                 *     }
                 */
                "application/json": components["schemas"]["SimulateRequest"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "criterion": 0,
                     *       "delta_rad": [
                     *         0,
                     *         10,
                     *         20,
                     *         30
                     *       ],
                     *       "errors": {
                     *         "averaged_gamma_rad": 0.5894350004737404,
                     *         "averaged_psi_rad": 0.5993461883110915,
                     *         "averaged_theta_rad": 0.4334151875447156,
                     *         "exact_phase_rate_rad_s": 7.49696582591497e-10,
                     *         "final_theta_averaged_rad": 0.3926993623839305,
                     *         "fresnel_gamma_rad": 0.5894350004737405,
                     *         "fresnel_psi_rad": 0.5993461883110915,
                     *         "fresnel_theta_rad": 0.4334151875447156,
                     *         "max_theta_averaged_rad": 0.01803766404495266,
                     *         "mean_theta2_averaged_rel": 0.07378633669736279,
                     *         "small_angle_theta_rad": 0.005058816291429569,
                     *         "transverse_rate_drift_rad_s": 3.75290687415486e-10,
                     *         "truncated_rate_rad_s": 7.49696582591497e-10
                     *       },
                     *       "final_theta_averaged_rad": 0.5064940316143434,
                     *       "final_theta_rad": 0.11379466923041287,
                     *       "fresnel_case": 1,
                     *       "g": -0.3055555555555556,
                     *       "gamma_approx_rad": [
                     *         0.1,
                     *         0.39756455387944856,
                     *         -0.035214579895649384,
                     *         -0.13612248230877386
                     *       ],
                     *       "gamma_averaged_rad": [
                     *         0.1,
                     *         0.39756455387944856,
                     *         -0.035214579895649356,
                     *         -0.13612248230877386
                     *       ],
                     *       "gamma_rad": [
                     *         0.1,
                     *         0.37414358696367955,
                     *         -0.08530222417393404,
                     *         -0.07478208029809813
                     *       ],
                     *       "inputs": {
                     *         "a1": 2.5,
                     *         "a2": 2.5,
                     *         "burn_time_s": 25,
                     *         "c1": 0.9,
                     *         "c2": 0.3,
                     *         "centre_of_mass": null,
                     *         "delta0_rad": 0,
                     *         "delta_a": 0,
                     *         "delta_c": 0,
                     *         "g0": null,
                     *         "gamma0_rad": 0.1,
                     *         "m_delta_n_m": 0,
                     *         "n_samples": 51,
                     *         "phi0_rad": 0,
                     *         "psi0_rad": 0.1,
                     *         "r0_rad_s": 0,
                     *         "s0_rad": 0,
                     *         "sigma0_rad_s": 20,
                     *         "transverse_rate_rad_s": 1.1,
                     *         "transverse_rate_sign": 1
                     *       },
                     *       "k": 5.555555555555555,
                     *       "kappa_rad_s2": 0,
                     *       "max_theta_averaged_rad": 0.5341448956826776,
                     *       "max_theta_rad": 0.516107231637725,
                     *       "mean_theta2": 0.13561104194945467,
                     *       "mean_theta2_averaged": 0.14561728395061732,
                     *       "mean_theta2_small_angle": 0.1367851962207688,
                     *       "message": "The solver successfully reached the end of the integration interval.",
                     *       "mu": 0,
                     *       "omega_rad_s": -3.6,
                     *       "p2_rad_s": [
                     *         0,
                     *         -1.071232393963362,
                     *         0.4867724875730847,
                     *         0.8500409363150462
                     *       ],
                     *       "phi_rad": [
                     *         0,
                     *         0.13618107539882876,
                     *         0.1948419139249535,
                     *         0.2732165255136694
                     *       ],
                     *       "psi_approx_rad": [
                     *         0.1,
                     *         -0.2749784178228878,
                     *         -0.47956507165765616,
                     *         -0.011621621239750524
                     *       ],
                     *       "psi_averaged_rad": [
                     *         0.1,
                     *         -0.2749784178228878,
                     *         -0.47956507165765605,
                     *         -0.011621621239750524
                     *       ],
                     *       "psi_rad": [
                     *         0.1,
                     *         -0.3030330559047756,
                     *         -0.433232754301326,
                     *         0.04505700665930673
                     *       ],
                     *       "q2_rad_s": [
                     *         1.1,
                     *         -0.24992230415882402,
                     *         -0.9864342578339569,
                     *         0.6981621635063222
                     *       ],
                     *       "r2_rad_s": [
                     *         0,
                     *         0,
                     *         0,
                     *         0
                     *       ],
                     *       "region": "L",
                     *       "sigma_rad_s": [
                     *         20,
                     *         20,
                     *         20,
                     *         20
                     *       ],
                     *       "success": true,
                     *       "t_max_theta_s": 12.392803698769805,
                     *       "t_s": [
                     *         0,
                     *         0.5,
                     *         1,
                     *         1.5
                     *       ],
                     *       "tau_bar": 0,
                     *       "theta_approx_rad": [
                     *         0.1414213562373095,
                     *         0.4833949780146083,
                     *         0.48085624108587793,
                     *         0.1366176865202404
                     *       ],
                     *       "theta_averaged_rad": [
                     *         0.1414213562373095,
                     *         0.4833949780146083,
                     *         0.4808562410858778,
                     *         0.1366176865202404
                     *       ],
                     *       "theta_rad": [
                     *         0.1413032986961242,
                     *         0.47692909538064554,
                     *         0.4410281560339839,
                     *         0.0872852051988066
                     *       ],
                     *       "theta_small_angle_rad": [
                     *         0.1414213562373095,
                     *         0.48146906093438163,
                     *         0.44155077720295455,
                     *         0.08730689195480508
                     *       ],
                     *       "transverse_rate_rad_s": 1.1,
                     *       "warnings": []
                     *     }
                     */
                    "application/json": components["schemas"]["SimulationOut"];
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    coaxial_simulation_report: {
        parameters: {
            query?: {
                /** @description Send as an attachment */
                download?: boolean;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "n_samples": 51
                 *     }
                 */
                "application/json": components["schemas"]["SimulateRequest"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example <!DOCTYPE html>
                     *     <html lang="en"><head><meta charset="utf-8">
                     *     <meta http-equiv="Content-Security-Policy" content="default-src &#x27;none&#x27;; script-src &#x27;sha256-O24V1F27f8pb0glCkelh3cVHLNiHAJ5gCaVtq2aNch8=&#x27; &#x27;sha256-UxTkytnMHTKo4ojIRwXFeUJSPZF08UoTLj8Ep3ziNus=&#x27;; style-src &#x27;u
                     */
                    "text/html": string;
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    list_datasets: {
        parameters: {
            query?: {
                /** @description Items per page (1 to 1000) */
                limit?: number;
                /** @description Items to skip (0 to 1,000,000,000) */
                offset?: number;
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
                    /**
                     * @example {
                     *       "items": [
                     *         {
                     *           "created_at": "2026-12-18T17:00:07.691164Z",
                     *           "filename": "salyut7-kosmos1686-1986.json",
                     *           "format": "json",
                     *           "id": "55e738b76ee34caf8aa80bb987e23350",
                     *           "intervals": [
                     *             {
                     *               "label": "interval 1",
                     *               "n_points": 5,
                     *               "start_offset_days": 0,
                     *               "t0": "1986-10-01T00:00:00Z"
                     *             },
                     *             {
                     *               "label": "interval 2",
                     *               "n_points": 4,
                     *               "start_offset_days": 0,
                     *               "t0": "1986-10-07T00:00:00Z"
                     *             },
                     *             {
                     *               "label": "interval 3",
                     *               "n_points": 4,
                     *               "start_offset_days": 0,
                     *               "t0": "1986-10-14T00:00:00Z"
                     *             },
                     *             {
                     *               "label": "interval 4",
                     *               "n_points": 6,
                     *               "start_offset_days": 0,
                     *               "t0": "1986-10-23T00:00:00Z"
                     *             }
                     *           ],
                     *           "n_points": 28,
                     *           "name": "Salyut-7–Kosmos-1686, October–November 1986",
                     *           "revision": 1,
                     *           "sha256": "3ddee606fa6ee606af7b8770edc353f771182f5d361d1b9f2c46f4d38d62e947"
                     *         },
                     *         {
                     *           "created_at": "2026-12-18T17:00:06.548589Z",
                     *           "filename": "log.csv",
                     *           "format": "csv",
                     *           "id": "535c00caf63c46d6bf29ca42f03219b2",
                     *           "intervals": [
                     *             {
                     *               "label": "1",
                     *               "n_points": 4,
                     *               "start_offset_days": 0,
                     *               "t0": "1986-10-01T00:00:00Z"
                     *             }
                     *           ],
                     *           "n_points": 4,
                     *           "name": "log",
                     *           "revision": 1,
                     *           "sha256": "3be97b345faecc07f57d4a637b1b8c853091dcf7dff636f75302cfef68755dc7"
                     *         },
                     *         {
                     *           "created_at": "2026-12-18T17:00:06.427753Z",
                     *           "filename": "log.csv",
                     *           "format": "csv",
                     *           "id": "3f54015b7f364b84ac321194beaa2e59",
                     *           "intervals": [
                     *             {
                     *               "label": "1",
                     *               "n_points": 6,
                     *               "start_offset_days": 0,
                     *               "t0": "1986-10-01T00:00:00Z"
                     *             }
                     *           ],
                     *           "n_points": 6,
                     *           "name": "first interval",
                     *           "revision": 2,
                     *           "sha256": "3be97b345faecc07f57d4a637b1b8c853091dcf7dff636f75302cfef68755dc7"
                     *         }
                     *       ],
                     *       "total": 3
                     *     }
                     */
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
            /** @description Invalid input (problem+json naming the field, line, column or limit) */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    upload_dataset: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "file": "date;omega1_deg_s\n1.10.1986;0,420\n2.10.1986;0,350\n4.10.1986;0,242\n5.10.1986;0,226\n",
                 *       "name": "first interval"
                 *     }
                 */
                "multipart/form-data": components["schemas"]["Body_upload_dataset"];
            };
        };
        responses: {
            /** @description Successful Response */
            201: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "created_at": "2026-12-18T17:00:06.427753Z",
                     *       "filename": "log.csv",
                     *       "format": "csv",
                     *       "id": "3f54015b7f364b84ac321194beaa2e59",
                     *       "intervals": [
                     *         {
                     *           "label": "1",
                     *           "n_points": 4,
                     *           "start_offset_days": 0,
                     *           "t0": "1986-10-01T00:00:00Z"
                     *         }
                     *       ],
                     *       "n_points": 4,
                     *       "name": "first interval",
                     *       "revision": 1,
                     *       "sha256": "3be97b345faecc07f57d4a637b1b8c853091dcf7dff636f75302cfef68755dc7"
                     *     }
                     */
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    get_dataset: {
        parameters: {
            query?: {
                /** @description Show the dataset as it was after this revision (1: the upload) */
                revision?: number | null;
            };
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
                    /**
                     * @example {
                     *       "created_at": "2026-12-18T17:00:06.427753Z",
                     *       "filename": "log.csv",
                     *       "format": "csv",
                     *       "id": "3f54015b7f364b84ac321194beaa2e59",
                     *       "intervals": [
                     *         {
                     *           "label": "1",
                     *           "n_points": 6,
                     *           "points": {
                     *             "omega1_deg_s": [
                     *               0.42,
                     *               0.35,
                     *               0.242,
                     *               0.22599999999999998
                     *             ],
                     *             "t_days": [
                     *               0,
                     *               1,
                     *               3,
                     *               4
                     *             ]
                     *           },
                     *           "start_offset_days": 0,
                     *           "t0": "1986-10-01T00:00:00Z"
                     *         }
                     *       ],
                     *       "n_points": 6,
                     *       "name": "first interval",
                     *       "revision": 2,
                     *       "sha256": "3be97b345faecc07f57d4a637b1b8c853091dcf7dff636f75302cfef68755dc7"
                     *     }
                     */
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    delete_dataset: {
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    list_fits: {
        parameters: {
            query?: {
                /** @description Items per page (1 to 1000) */
                limit?: number;
                /** @description Items to skip (0 to 1,000,000,000) */
                offset?: number;
            };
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
                    /**
                     * @example {
                     *       "items": [
                     *         {
                     *           "created_at": "2026-12-18T17:00:07.947979Z",
                     *           "dataset_id": "3f54015b7f364b84ac321194beaa2e59",
                     *           "domain": {
                     *             "limited_by_max": "cos²β₀ ≥ 0.99",
                     *             "limited_by_min": "resonance l=1 (2.7)",
                     *             "omega_max_deg_s": 0.45847142857142875,
                     *             "omega_min_deg_s": 0.13323223427420655
                     *           },
                     *           "id": "a1ff639e7a6f4fe5b79bea695a2dbaf8",
                     *           "intervals": [
                     *             {
                     *               "aic": 8.089857388677956,
                     *               "bic": 6.8624461109177375,
                     *               "chi2_p_value": 0.003848489240582962,
                     *               "chi2_reduced": 5.560074612736837,
                     *               "ci_method": "profile-likelihood-chi2",
                     *               "covariance_deg_s_days": [
                     *                 [
                     *                   0.00001856210870972328,
                     *                   -0.000566187023819764
                     *                 ],
                     *                 [
                     *                   -0.0005661870238197639,
                     *                   0.04035907682103062
                     *                 ]
                     *               ],
                     *               "durbin_watson": 2.2590186239767163,
                     *               "excluded": [
                     *                 false,
                     *                 false,
                     *                 false,
                     *                 false
                     *               ],
                     *               "fitted_deg_s": [
                     *                 0.41643357416598936,
                     *                 0.352883474842144,
                     *                 0.25339759637373854,
                     *                 0.21472770178076325
                     *               ],
                     *               "label": "1",
                     *               "leverage": [
                     *                 0.742484348388931,
                     *                 0.3129150525387233,
                     *                 0.40182703704714684,
                     *                 0.5427735620251991
                     *               ],
                     *               "message": "`ftol` termination condition is satisfied.",
                     *               "n_fitted": 4,
                     *               "n_points": 4,
                     *               "omega0_deg_s": 0.41643357416598936,
                     *               "omega0_stderr_deg_s": 0.004308376574734766,
                     *               "omega0_stderr_scaled_deg_s": 0.010159070301744825,
                     *               "omega0_tau_correlation": -0.654147436890376,
                     *               "omega0_wald_ci95_deg_s": [
                     *                 0.4079893112476732,
                     *                 0.42487783708430554
                     *               ],
                     *               "omega1_deg_s": [
                     *                 0.42,
                     *                 0.35,
                     *                 0.242,
                     *                 0.22599999999999998
                     *               ],
                     *               "outside_domain": [
                     *                 false,
                     *                 false,
                     *                 false,
                     *                 false
                     *               ],
                     *               "paper_sigma_deg_s": null,
                     *               "paper_tau_days": null,
                     *               "residuals_deg_s": [
                     *                 0.0035664258340106555,
                     *                 -0.0028834748421440173,
                     *                 -0.011397596373738552,
                     *                 0.011272298219236733
                     *               ],
                     *               "respin_after_days": 6.8822978612352115,
                     *               "respin_date": "1986-10-07T21:10:30.535211Z",
                     *               "runs_test_n_runs": 3,
                     *               "runs_test_p_value": 1,
                     *               "sigma_deg_s": 0.008336721937261099,
                     *               "standardized_residuals": [
                     *                 1.4055987994852819,
                     *                 -0.69573034372612,
                     *                 -2.9473375632406755,
                     *                 3.334086003535358
                     *               ],
                     *               "success": true,
                     *               "t0": "1986-10-01T00:00:00Z",
                     *               "t_days": [
                     *                 0,
                     *                 1,
                     *                 3,
                     *                 4
                     *               ],
                     *               "tau_ci95_days": [
                     *                 5.664479620852623,
                     *                 6.460545383699508
                     *               ],
                     *               "tau_ci95_scaled_days": [
                     *                 4.460277632445205,
                     *                 9.013799288895482
                     *               ],
                     *               "tau_days": 6.039046290174009,
                     *               "tau_stderr_days": 0.20089568641718175,
                     *               "tau_stderr_scaled_days": 0.4737082207710861,
                     *               "tau_wald_ci95_days": [
                     *                 5.6452979801468794,
                     *                 6.432794600201138
                     *               ],
                     *               "wald_method": "normal",
                     *               "warnings": [
                     *                 "the χ² test rejects the stated measurement sigma at the 1% level (χ²ᵣ = 5.56 on 2 degrees of freedom, p = 0.0038): the error bars and the interval that take it as exact are too narrow; those with σ·√χ²ᵣ do not"
                     *               ]
                     *             }
                     *           ],
                     *           "options": {
                     *             "excluded_points": [],
                     *             "lambda": 0.056,
                     *             "omega0_deg_s": 0.067,
                     *             "sigma_deg_s": 0.005,
                     *             "threshold_deg_s": null
                     *           },
                     *           "revision": 1,
                     *           "spinlab_version": "0.1.0",
                     *           "summary": {
                     *             "chi2": null,
                     *             "dof": null,
                     *             "n_intervals": 1,
                     *             "p_value": null,
                     *             "paper_tau_mean_days": null,
                     *             "paper_tau_std_days": null,
                     *             "tau_mean_days": 6.039046290174009,
                     *             "tau_std_days": null,
                     *             "tau_weighted_days": 6.039046290174009,
                     *             "tau_weighted_stderr_days": 0.20089568641718175,
                     *             "warnings": [
                     *               "only one interval has a standard error: no χ² test of a common τ"
                     *             ]
                     *           }
                     *         },
                     *         {
                     *           "created_at": "2026-12-18T17:00:08.122278Z",
                     *           "dataset_id": "3f54015b7f364b84ac321194beaa2e59",
                     *           "domain": {
                     *             "limited_by_max": "cos²β₀ ≥ 0.99",
                     *             "limited_by_min": "resonance l=1 (2.7)",
                     *             "omega_max_deg_s": 0.45847142857142875,
                     *             "omega_min_deg_s": 0.13323223427420655
                     *           },
                     *           "id": "0fcdf21410fa4a75a93cc74b2f911986",
                     *           "intervals": [
                     *             {
                     *               "aic": -34.29668154370632,
                     *               "bic": -35.524092821466546,
                     *               "chi2_p_value": null,
                     *               "chi2_reduced": null,
                     *               "ci_method": "profile-likelihood-F",
                     *               "covariance_deg_s_days": [
                     *                 [
                     *                   0.00010320670939579378,
                     *                   -0.0031480420972012967
                     *                 ],
                     *                 [
                     *                   -0.0031480420972012976,
                     *                   0.22439947842610827
                     *                 ]
                     *               ],
                     *               "durbin_watson": 2.259018623976721,
                     *               "excluded": [
                     *                 false,
                     *                 false,
                     *                 false,
                     *                 false
                     *               ],
                     *               "fitted_deg_s": [
                     *                 0.4164335741659893,
                     *                 0.35288347484214394,
                     *                 0.2533975963737386,
                     *                 0.21472770178076328
                     *               ],
                     *               "label": "1",
                     *               "leverage": [
                     *                 0.742484348388931,
                     *                 0.3129150525387232,
                     *                 0.40182703704714673,
                     *                 0.5427735620251991
                     *               ],
                     *               "message": "`ftol` termination condition is satisfied.",
                     *               "n_fitted": 4,
                     *               "n_points": 4,
                     *               "omega0_deg_s": 0.4164335741659893,
                     *               "omega0_stderr_deg_s": 0.010159070301744828,
                     *               "omega0_stderr_scaled_deg_s": null,
                     *               "omega0_tau_correlation": -0.6541474368903757,
                     *               "omega0_wald_ci95_deg_s": [
                     *                 0.3727226226004702,
                     *                 0.4601445257315084
                     *               ],
                     *               "omega1_deg_s": [
                     *                 0.42,
                     *                 0.35,
                     *                 0.242,
                     *                 0.22599999999999998
                     *               ],
                     *               "outside_domain": [
                     *                 false,
                     *                 false,
                     *                 false,
                     *                 false
                     *               ],
                     *               "paper_sigma_deg_s": null,
                     *               "paper_tau_days": null,
                     *               "residuals_deg_s": [
                     *                 0.0035664258340107054,
                     *                 -0.0028834748421439674,
                     *                 -0.0113975963737386,
                     *                 0.011272298219236709
                     *               ],
                     *               "respin_after_days": 6.88229786123521,
                     *               "respin_date": "1986-10-07T21:10:30.535211Z",
                     *               "runs_test_n_runs": 3,
                     *               "runs_test_p_value": 1,
                     *               "sigma_deg_s": 0.00833672193726111,
                     *               "standardized_residuals": [
                     *                 0.5961026709439821,
                     *                 -0.2950534080590928,
                     *                 -1.249941159785171,
                     *                 1.4139579320871156
                     *               ],
                     *               "success": true,
                     *               "t0": "1986-10-01T00:00:00Z",
                     *               "t_days": [
                     *                 0,
                     *                 1,
                     *                 3,
                     *                 4
                     *               ],
                     *               "tau_ci95_days": [
                     *                 4.460277632445204,
                     *                 9.013799288895482
                     *               ],
                     *               "tau_ci95_scaled_days": null,
                     *               "tau_days": 6.039046290174009,
                     *               "tau_stderr_days": 0.4737082207710863,
                     *               "tau_stderr_scaled_days": null,
                     *               "tau_wald_ci95_days": [
                     *                 4.000844320968534,
                     *                 8.077248259379484
                     *               ],
                     *               "wald_method": "student-t",
                     *               "warnings": []
                     *             }
                     *           ],
                     *           "options": {
                     *             "excluded_points": [],
                     *             "lambda": 0.056,
                     *             "omega0_deg_s": 0.067,
                     *             "sigma_deg_s": null,
                     *             "threshold_deg_s": null
                     *           },
                     *           "revision": 1,
                     *           "spinlab_version": "0.1.0",
                     *           "summary": {
                     *             "chi2": null,
                     *             "dof": null,
                     *             "n_intervals": 1,
                     *             "p_value": null,
                     *             "paper_tau_mean_days": null,
                     *             "paper_tau_std_days": null,
                     *             "tau_mean_days": 6.039046290174009,
                     *             "tau_std_days": null,
                     *             "tau_weighted_days": 6.039046290174009,
                     *             "tau_weighted_stderr_days": 0.4737082207710863,
                     *             "warnings": [
                     *               "only one interval has a standard error: no χ² test of a common τ"
                     *             ]
                     *           }
                     *         }
                     *       ]
                     *     }
                     */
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    create_fit: {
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
                /**
                 * @example {
                 *       "sigma_deg_s": 0.005
                 *     }
                 */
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
                    /**
                     * @example {
                     *       "created_at": "2026-12-18T17:00:07.947979Z",
                     *       "dataset_id": "3f54015b7f364b84ac321194beaa2e59",
                     *       "domain": {
                     *         "limited_by_max": "cos²β₀ ≥ 0.99",
                     *         "limited_by_min": "resonance l=1 (2.7)",
                     *         "omega_max_deg_s": 0.45847142857142875,
                     *         "omega_min_deg_s": 0.13323223427420655
                     *       },
                     *       "id": "a1ff639e7a6f4fe5b79bea695a2dbaf8",
                     *       "intervals": [
                     *         {
                     *           "aic": 8.089857388677956,
                     *           "bic": 6.8624461109177375,
                     *           "chi2_p_value": 0.003848489240582962,
                     *           "chi2_reduced": 5.560074612736837,
                     *           "ci_method": "profile-likelihood-chi2",
                     *           "covariance_deg_s_days": [
                     *             [
                     *               0.00001856210870972328,
                     *               -0.000566187023819764
                     *             ],
                     *             [
                     *               -0.0005661870238197639,
                     *               0.04035907682103062
                     *             ]
                     *           ],
                     *           "durbin_watson": 2.2590186239767163,
                     *           "excluded": [
                     *             false,
                     *             false,
                     *             false,
                     *             false
                     *           ],
                     *           "fitted_deg_s": [
                     *             0.41643357416598936,
                     *             0.352883474842144,
                     *             0.25339759637373854,
                     *             0.21472770178076325
                     *           ],
                     *           "label": "1",
                     *           "leverage": [
                     *             0.742484348388931,
                     *             0.3129150525387233,
                     *             0.40182703704714684,
                     *             0.5427735620251991
                     *           ],
                     *           "message": "`ftol` termination condition is satisfied.",
                     *           "n_fitted": 4,
                     *           "n_points": 4,
                     *           "omega0_deg_s": 0.41643357416598936,
                     *           "omega0_stderr_deg_s": 0.004308376574734766,
                     *           "omega0_stderr_scaled_deg_s": 0.010159070301744825,
                     *           "omega0_tau_correlation": -0.654147436890376,
                     *           "omega0_wald_ci95_deg_s": [
                     *             0.4079893112476732,
                     *             0.42487783708430554
                     *           ],
                     *           "omega1_deg_s": [
                     *             0.42,
                     *             0.35,
                     *             0.242,
                     *             0.22599999999999998
                     *           ],
                     *           "outside_domain": [
                     *             false,
                     *             false,
                     *             false,
                     *             false
                     *           ],
                     *           "paper_sigma_deg_s": null,
                     *           "paper_tau_days": null,
                     *           "residuals_deg_s": [
                     *             0.0035664258340106555,
                     *             -0.0028834748421440173,
                     *             -0.011397596373738552,
                     *             0.011272298219236733
                     *           ],
                     *           "respin_after_days": 6.8822978612352115,
                     *           "respin_date": "1986-10-07T21:10:30.535211Z",
                     *           "runs_test_n_runs": 3,
                     *           "runs_test_p_value": 1,
                     *           "sigma_deg_s": 0.008336721937261099,
                     *           "standardized_residuals": [
                     *             1.4055987994852819,
                     *             -0.69573034372612,
                     *             -2.9473375632406755,
                     *             3.334086003535358
                     *           ],
                     *           "success": true,
                     *           "t0": "1986-10-01T00:00:00Z",
                     *           "t_days": [
                     *             0,
                     *             1,
                     *             3,
                     *             4
                     *           ],
                     *           "tau_ci95_days": [
                     *             5.664479620852623,
                     *             6.460545383699508
                     *           ],
                     *           "tau_ci95_scaled_days": [
                     *             4.460277632445205,
                     *             9.013799288895482
                     *           ],
                     *           "tau_days": 6.039046290174009,
                     *           "tau_stderr_days": 0.20089568641718175,
                     *           "tau_stderr_scaled_days": 0.4737082207710861,
                     *           "tau_wald_ci95_days": [
                     *             5.6452979801468794,
                     *             6.432794600201138
                     *           ],
                     *           "wald_method": "normal",
                     *           "warnings": [
                     *             "the χ² test rejects the stated measurement sigma at the 1% level (χ²ᵣ = 5.56 on 2 degrees of freedom, p = 0.0038): the error bars and the interval that take it as exact are too narrow; those with σ·√χ²ᵣ do not"
                     *           ]
                     *         }
                     *       ],
                     *       "options": {
                     *         "excluded_points": [],
                     *         "lambda": 0.056,
                     *         "omega0_deg_s": 0.067,
                     *         "sigma_deg_s": 0.005,
                     *         "threshold_deg_s": null
                     *       },
                     *       "revision": 1,
                     *       "spinlab_version": "0.1.0",
                     *       "summary": {
                     *         "chi2": null,
                     *         "dof": null,
                     *         "n_intervals": 1,
                     *         "p_value": null,
                     *         "paper_tau_mean_days": null,
                     *         "paper_tau_std_days": null,
                     *         "tau_mean_days": 6.039046290174009,
                     *         "tau_std_days": null,
                     *         "tau_weighted_days": 6.039046290174009,
                     *         "tau_weighted_stderr_days": 0.20089568641718175,
                     *         "warnings": [
                     *           "only one interval has a standard error: no χ² test of a common τ"
                     *         ]
                     *       }
                     *     }
                     */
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    get_fit: {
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
                    /**
                     * @example {
                     *       "created_at": "2026-12-18T17:00:07.947979Z",
                     *       "dataset_id": "3f54015b7f364b84ac321194beaa2e59",
                     *       "domain": {
                     *         "limited_by_max": "cos²β₀ ≥ 0.99",
                     *         "limited_by_min": "resonance l=1 (2.7)",
                     *         "omega_max_deg_s": 0.45847142857142875,
                     *         "omega_min_deg_s": 0.13323223427420655
                     *       },
                     *       "id": "a1ff639e7a6f4fe5b79bea695a2dbaf8",
                     *       "intervals": [
                     *         {
                     *           "aic": 8.089857388677956,
                     *           "bic": 6.8624461109177375,
                     *           "chi2_p_value": 0.003848489240582962,
                     *           "chi2_reduced": 5.560074612736837,
                     *           "ci_method": "profile-likelihood-chi2",
                     *           "covariance_deg_s_days": [
                     *             [
                     *               0.00001856210870972328,
                     *               -0.000566187023819764
                     *             ],
                     *             [
                     *               -0.0005661870238197639,
                     *               0.04035907682103062
                     *             ]
                     *           ],
                     *           "durbin_watson": 2.2590186239767163,
                     *           "excluded": [
                     *             false,
                     *             false,
                     *             false,
                     *             false
                     *           ],
                     *           "fitted_deg_s": [
                     *             0.41643357416598936,
                     *             0.352883474842144,
                     *             0.25339759637373854,
                     *             0.21472770178076325
                     *           ],
                     *           "label": "1",
                     *           "leverage": [
                     *             0.742484348388931,
                     *             0.3129150525387233,
                     *             0.40182703704714684,
                     *             0.5427735620251991
                     *           ],
                     *           "message": "`ftol` termination condition is satisfied.",
                     *           "n_fitted": 4,
                     *           "n_points": 4,
                     *           "omega0_deg_s": 0.41643357416598936,
                     *           "omega0_stderr_deg_s": 0.004308376574734766,
                     *           "omega0_stderr_scaled_deg_s": 0.010159070301744825,
                     *           "omega0_tau_correlation": -0.654147436890376,
                     *           "omega0_wald_ci95_deg_s": [
                     *             0.4079893112476732,
                     *             0.42487783708430554
                     *           ],
                     *           "omega1_deg_s": [
                     *             0.42,
                     *             0.35,
                     *             0.242,
                     *             0.22599999999999998
                     *           ],
                     *           "outside_domain": [
                     *             false,
                     *             false,
                     *             false,
                     *             false
                     *           ],
                     *           "paper_sigma_deg_s": null,
                     *           "paper_tau_days": null,
                     *           "residuals_deg_s": [
                     *             0.0035664258340106555,
                     *             -0.0028834748421440173,
                     *             -0.011397596373738552,
                     *             0.011272298219236733
                     *           ],
                     *           "respin_after_days": 6.8822978612352115,
                     *           "respin_date": "1986-10-07T21:10:30.535211Z",
                     *           "runs_test_n_runs": 3,
                     *           "runs_test_p_value": 1,
                     *           "sigma_deg_s": 0.008336721937261099,
                     *           "standardized_residuals": [
                     *             1.4055987994852819,
                     *             -0.69573034372612,
                     *             -2.9473375632406755,
                     *             3.334086003535358
                     *           ],
                     *           "success": true,
                     *           "t0": "1986-10-01T00:00:00Z",
                     *           "t_days": [
                     *             0,
                     *             1,
                     *             3,
                     *             4
                     *           ],
                     *           "tau_ci95_days": [
                     *             5.664479620852623,
                     *             6.460545383699508
                     *           ],
                     *           "tau_ci95_scaled_days": [
                     *             4.460277632445205,
                     *             9.013799288895482
                     *           ],
                     *           "tau_days": 6.039046290174009,
                     *           "tau_stderr_days": 0.20089568641718175,
                     *           "tau_stderr_scaled_days": 0.4737082207710861,
                     *           "tau_wald_ci95_days": [
                     *             5.6452979801468794,
                     *             6.432794600201138
                     *           ],
                     *           "wald_method": "normal",
                     *           "warnings": [
                     *             "the χ² test rejects the stated measurement sigma at the 1% level (χ²ᵣ = 5.56 on 2 degrees of freedom, p = 0.0038): the error bars and the interval that take it as exact are too narrow; those with σ·√χ²ᵣ do not"
                     *           ]
                     *         }
                     *       ],
                     *       "options": {
                     *         "excluded_points": [],
                     *         "lambda": 0.056,
                     *         "omega0_deg_s": 0.067,
                     *         "sigma_deg_s": 0.005,
                     *         "threshold_deg_s": null
                     *       },
                     *       "revision": 1,
                     *       "spinlab_version": "0.1.0",
                     *       "summary": {
                     *         "chi2": null,
                     *         "dof": null,
                     *         "n_intervals": 1,
                     *         "p_value": null,
                     *         "paper_tau_mean_days": null,
                     *         "paper_tau_std_days": null,
                     *         "tau_mean_days": 6.039046290174009,
                     *         "tau_std_days": null,
                     *         "tau_weighted_days": 6.039046290174009,
                     *         "tau_weighted_stderr_days": 0.20089568641718175,
                     *         "warnings": [
                     *           "only one interval has a standard error: no χ² test of a common τ"
                     *         ]
                     *       }
                     *     }
                     */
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    get_fit_figures: {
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
                    /** @example {} */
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    get_fit_report: {
        parameters: {
            query?: {
                /** @description Plan's confidence */
                confidence?: number;
                /** @description Send as an attachment */
                download?: boolean;
                /** @description Plan's horizon */
                horizon_days?: number;
                /** @description |Ω| a spin-up restores, deg/s; omitted: Ω_max */
                omega_restored_deg_s?: number | null;
                /** @description Include a re-spin plan from this fit (POST /planning/respin) */
                respin?: boolean;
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
                    /**
                     * @example <!DOCTYPE html>
                     *     <html lang="en"><head><meta charset="utf-8">
                     *     <meta http-equiv="Content-Security-Policy" content="default-src &#x27;none&#x27;; script-src &#x27;sha256-O24V1F27f8pb0glCkelh3cVHLNiHAJ5gCaVtq2aNch8=&#x27; &#x27;sha256-UxTkytnMHTKo4ojIRwXFeUJSPZF08UoTLj8Ep3ziNus=&#x27;; style-src &#x27;u
                     */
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    append_measurements: {
        parameters: {
            query?: never;
            header?: {
                "Idempotency-Key"?: string | null;
            };
            path: {
                dataset_id: string;
            };
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example date;omega1_deg_s
                 *     6.10.1986;0,212
                 *     7.10.1986;0,198
                 */
                "application/json": Record<string, never>;
                /**
                 * @example date;omega1_deg_s
                 *     6.10.1986;0,212
                 *     7.10.1986;0,198
                 */
                "text/csv": string;
            };
        };
        responses: {
            /** @description Successful Response */
            201: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "dataset_id": "3f54015b7f364b84ac321194beaa2e59",
                     *       "extended_interval": "1",
                     *       "format": "csv",
                     *       "intervals": [
                     *         {
                     *           "label": "1",
                     *           "n_points": 6,
                     *           "start_offset_days": 0,
                     *           "t0": "1986-10-01T00:00:00Z"
                     *         }
                     *       ],
                     *       "n_points": 6,
                     *       "n_points_added": 2,
                     *       "new_intervals": [],
                     *       "refit_job_id": null,
                     *       "revision": 2,
                     *       "sha256": "2e88b659ecd61f215bc71825f2e675c2529fc9ba3e35bc0c51414ec91522c26d"
                     *     }
                     */
                    "application/json": components["schemas"]["AppendOut"];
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    get_dataset_original: {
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
                    /**
                     * @example date;omega1_deg_s
                     *     1.10.1986;0,420
                     *     2.10.1986;0,350
                     *     4.10.1986;0,242
                     *     5.10.1986;0,226
                     */
                    "text/csv": string;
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    list_revisions: {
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
                    /**
                     * @example {
                     *       "items": [
                     *         {
                     *           "created_at": "2026-12-18T17:00:06.427753Z",
                     *           "created_by": "initial-admin",
                     *           "format": "csv",
                     *           "n_intervals": 1,
                     *           "n_points": 4,
                     *           "n_points_added": 4,
                     *           "revision": 1,
                     *           "sha256": "3be97b345faecc07f57d4a637b1b8c853091dcf7dff636f75302cfef68755dc7"
                     *         },
                     *         {
                     *           "created_at": "2026-12-18T17:00:15.584560Z",
                     *           "created_by": "initial-admin",
                     *           "format": "csv",
                     *           "n_intervals": 1,
                     *           "n_points": 6,
                     *           "n_points_added": 2,
                     *           "revision": 2,
                     *           "sha256": "2e88b659ecd61f215bc71825f2e675c2529fc9ba3e35bc0c51414ec91522c26d"
                     *         }
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["RevisionList"];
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    get_revision_original: {
        parameters: {
            query?: never;
            header?: never;
            path: {
                dataset_id: string;
                /** @description 1: the upload */
                revision: number;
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
                    /**
                     * @example date;omega1_deg_s
                     *     6.10.1986;0,212
                     *     7.10.1986;0,198
                     */
                    "text/csv": string;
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    get_watch: {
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
                    /**
                     * @example {
                     *       "created_at": "2026-12-18T17:00:15.177877Z",
                     *       "dataset_id": "3f54015b7f364b84ac321194beaa2e59",
                     *       "history": [
                     *         {
                     *           "computed_at": "2026-12-18T17:00:15.385413Z",
                     *           "confidence": 0.9,
                     *           "interval_label": "1",
                     *           "last_measurement_at": "1986-10-05T00:00:00Z",
                     *           "n_points": 4,
                     *           "n_spinups_in_horizon": 5,
                     *           "omega0_deg_s": 0.4164335741659893,
                     *           "omega1_deg_s": 0.21472770178076328,
                     *           "omega1_measured_deg_s": 0.22599999999999998,
                     *           "respin_due_at": "1986-10-07T07:35:57.499957Z",
                     *           "respin_interval": [
                     *             "1986-10-07T04:01:14.044373Z",
                     *             "1986-10-08T16:32:16.315847Z"
                     *           ],
                     *           "respin_median_at": "1986-10-07T21:07:32.382150Z",
                     *           "revision": 1,
                     *           "sigma_deg_s": 0.00833672193726111,
                     *           "tau_ci95_days": [
                     *             4.460277632445204,
                     *             9.013799288895482
                     *           ],
                     *           "tau_days": 6.039046290174009,
                     *           "threshold_deg_s": 0.13323223427420655,
                     *           "warnings": []
                     *         },
                     *         {
                     *           "computed_at": "2026-12-18T17:00:15.829654Z",
                     *           "confidence": 0.9,
                     *           "interval_label": "1",
                     *           "last_measurement_at": "1986-10-07T00:00:00Z",
                     *           "n_points": 6,
                     *           "n_spinups_in_horizon": 4,
                     *           "omega0_deg_s": 0.40713522148837,
                     *           "omega1_deg_s": 0.17731214099913328,
                     *           "omega1_measured_deg_s": 0.198,
                     *           "respin_due_at": "1986-10-08T06:55:41.856617Z",
                     *           "respin_interval": [
                     *             "1986-10-08T01:49:26.242543Z",
                     *             "1986-10-10T04:30:45.278082Z"
                     *           ],
                     *           "respin_median_at": "1986-10-09T01:20:51.311152Z",
                     *           "revision": 2,
                     *           "sigma_deg_s": 0.015586694895631567,
                     *           "tau_ci95_days": [
                     *             5.605552855635175,
                     *             9.937305973458963
                     *           ],
                     *           "tau_days": 7.218186811505021,
                     *           "threshold_deg_s": 0.13323223427420655,
                     *           "warnings": []
                     *         }
                     *       ],
                     *       "latest": {
                     *         "computed_at": "2026-12-18T17:00:15.829654Z",
                     *         "confidence": 0.9,
                     *         "interval_label": "1",
                     *         "last_measurement_at": "1986-10-07T00:00:00Z",
                     *         "n_points": 6,
                     *         "n_spinups_in_horizon": 4,
                     *         "omega0_deg_s": 0.40713522148837,
                     *         "omega1_deg_s": 0.17731214099913328,
                     *         "omega1_measured_deg_s": 0.198,
                     *         "respin_due_at": "1986-10-08T06:55:41.856617Z",
                     *         "respin_interval": [
                     *           "1986-10-08T01:49:26.242543Z",
                     *           "1986-10-10T04:30:45.278082Z"
                     *         ],
                     *         "respin_median_at": "1986-10-09T01:20:51.311152Z",
                     *         "revision": 2,
                     *         "sigma_deg_s": 0.015586694895631567,
                     *         "tau_ci95_days": [
                     *           5.605552855635175,
                     *           9.937305973458963
                     *         ],
                     *         "tau_days": 7.218186811505021,
                     *         "threshold_deg_s": 0.13323223427420655,
                     *         "warnings": []
                     *       },
                     *       "name": "first interval",
                     *       "options": {
                     *         "confidence": 0.9,
                     *         "excluded_points": [],
                     *         "horizon_days": 30,
                     *         "lambda": 0.056,
                     *         "omega0_deg_s": 0.067,
                     *         "sigma_deg_s": null,
                     *         "threshold_deg_s": null
                     *       }
                     *     }
                     */
                    "application/json": components["schemas"]["WatchOut"];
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    put_watch: {
        parameters: {
            query?: never;
            header?: never;
            path: {
                dataset_id: string;
            };
            cookie?: never;
        };
        requestBody?: {
            content: {
                /**
                 * @example {
                 *       "confidence": 0.9,
                 *       "horizon_days": 30
                 *     }
                 */
                "application/json": components["schemas"]["WatchRequest"] | null;
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "created_at": "2026-12-18T17:00:15.177877Z",
                     *       "dataset_id": "3f54015b7f364b84ac321194beaa2e59",
                     *       "history": [
                     *         {
                     *           "computed_at": "2026-12-18T17:00:15.385413Z",
                     *           "confidence": 0.9,
                     *           "interval_label": "1",
                     *           "last_measurement_at": "1986-10-05T00:00:00Z",
                     *           "n_points": 4,
                     *           "n_spinups_in_horizon": 5,
                     *           "omega0_deg_s": 0.4164335741659893,
                     *           "omega1_deg_s": 0.21472770178076328,
                     *           "omega1_measured_deg_s": 0.22599999999999998,
                     *           "respin_due_at": "1986-10-07T07:35:57.499957Z",
                     *           "respin_interval": [
                     *             "1986-10-07T04:01:14.044373Z",
                     *             "1986-10-08T16:32:16.315847Z"
                     *           ],
                     *           "respin_median_at": "1986-10-07T21:07:32.382150Z",
                     *           "revision": 1,
                     *           "sigma_deg_s": 0.00833672193726111,
                     *           "tau_ci95_days": [
                     *             4.460277632445204,
                     *             9.013799288895482
                     *           ],
                     *           "tau_days": 6.039046290174009,
                     *           "threshold_deg_s": 0.13323223427420655,
                     *           "warnings": []
                     *         }
                     *       ],
                     *       "latest": {
                     *         "computed_at": "2026-12-18T17:00:15.385413Z",
                     *         "confidence": 0.9,
                     *         "interval_label": "1",
                     *         "last_measurement_at": "1986-10-05T00:00:00Z",
                     *         "n_points": 4,
                     *         "n_spinups_in_horizon": 5,
                     *         "omega0_deg_s": 0.4164335741659893,
                     *         "omega1_deg_s": 0.21472770178076328,
                     *         "omega1_measured_deg_s": 0.22599999999999998,
                     *         "respin_due_at": "1986-10-07T07:35:57.499957Z",
                     *         "respin_interval": [
                     *           "1986-10-07T04:01:14.044373Z",
                     *           "1986-10-08T16:32:16.315847Z"
                     *         ],
                     *         "respin_median_at": "1986-10-07T21:07:32.382150Z",
                     *         "revision": 1,
                     *         "sigma_deg_s": 0.00833672193726111,
                     *         "tau_ci95_days": [
                     *           4.460277632445204,
                     *           9.013799288895482
                     *         ],
                     *         "tau_days": 6.039046290174009,
                     *         "threshold_deg_s": 0.13323223427420655,
                     *         "warnings": []
                     *       },
                     *       "name": "first interval",
                     *       "options": {
                     *         "confidence": 0.9,
                     *         "excluded_points": [],
                     *         "horizon_days": 30,
                     *         "lambda": 0.056,
                     *         "omega0_deg_s": 0.067,
                     *         "sigma_deg_s": null,
                     *         "threshold_deg_s": null
                     *       }
                     *     }
                     */
                    "application/json": components["schemas"]["WatchOut"];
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    delete_watch: {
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    create_salyut7_example: {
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
                    /**
                     * @example {
                     *       "created_at": "2026-12-18T17:00:07.691164Z",
                     *       "filename": "salyut7-kosmos1686-1986.json",
                     *       "format": "json",
                     *       "id": "55e738b76ee34caf8aa80bb987e23350",
                     *       "intervals": [
                     *         {
                     *           "label": "interval 1",
                     *           "n_points": 5,
                     *           "start_offset_days": 0,
                     *           "t0": "1986-10-01T00:00:00Z"
                     *         },
                     *         {
                     *           "label": "interval 2",
                     *           "n_points": 4,
                     *           "start_offset_days": 0,
                     *           "t0": "1986-10-07T00:00:00Z"
                     *         },
                     *         {
                     *           "label": "interval 3",
                     *           "n_points": 4,
                     *           "start_offset_days": 0,
                     *           "t0": "1986-10-14T00:00:00Z"
                     *         },
                     *         {
                     *           "label": "interval 4",
                     *           "n_points": 6,
                     *           "start_offset_days": 0,
                     *           "t0": "1986-10-23T00:00:00Z"
                     *         }
                     *       ],
                     *       "n_points": 28,
                     *       "name": "Salyut-7–Kosmos-1686, October–November 1986",
                     *       "revision": 1,
                     *       "sha256": "3ddee606fa6ee606af7b8770edc353f771182f5d361d1b9f2c46f4d38d62e947"
                     *     }
                     */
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    events: {
        parameters: {
            query?: {
                /** @description The API token, for clients that cannot send the Authorization header (a browser's EventSource); read by the authentication in front of the route */
                access_token?: string | null;
                /** @description Resume after this event id (as Last-Event-ID) */
                last_event_id?: number | null;
            };
            header?: {
                "Last-Event-ID"?: string | null;
            };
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
                    /**
                     * @example id: 1
                     *     event: job-finished
                     *     data: {"job_id":"96c626b081034144b9bf04879fa12aaf","status":"succeeded"}
                     *
                     *     id: 2
                     *     event: refit
                     *     data: {"dataset_id":"3f54015b7f364b84ac321194beaa2e59","revision":1,"interval_label":"1","tau_days":6.039046290174009,"omega1_deg_s":0.21472770178076328,"respin_due_at":"1986-10-07T07:35:57.499957+00:00"}
                     */
                    "text/event-stream": string;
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    compare_fits: {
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
                /**
                 * @example {
                 *       "fit_ids": [
                 *         "a1ff639e7a6f4fe5b79bea695a2dbaf8",
                 *         "0fcdf21410fa4a75a93cc74b2f911986"
                 *       ]
                 *     }
                 */
                "application/json": components["schemas"]["FitComparisonRequest"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "fits": [
                     *         {
                     *           "created_at": "2026-12-18T17:00:07.947979Z",
                     *           "dataset_id": "3f54015b7f364b84ac321194beaa2e59",
                     *           "dataset_name": "first interval",
                     *           "fit_id": "a1ff639e7a6f4fe5b79bea695a2dbaf8",
                     *           "n_intervals": 1,
                     *           "options_text": "weighted, σ = 0.005 deg/s, λ = 0.056, ω₀ = 0.067 deg/s, no point excluded",
                     *           "tau_mean_days": 6.039046290174009,
                     *           "tau_std_days": null,
                     *           "tau_weighted_days": 6.039046290174009,
                     *           "tau_weighted_stderr_days": 0.20089568641718175
                     *         },
                     *         {
                     *           "created_at": "2026-12-18T17:00:08.122278Z",
                     *           "dataset_id": "3f54015b7f364b84ac321194beaa2e59",
                     *           "dataset_name": "first interval",
                     *           "fit_id": "0fcdf21410fa4a75a93cc74b2f911986",
                     *           "n_intervals": 1,
                     *           "options_text": "unweighted, λ = 0.056, ω₀ = 0.067 deg/s, no point excluded",
                     *           "tau_mean_days": 6.039046290174009,
                     *           "tau_std_days": null,
                     *           "tau_weighted_days": 6.039046290174009,
                     *           "tau_weighted_stderr_days": 0.4737082207710863
                     *         }
                     *       ],
                     *       "intervals": [
                     *         {
                     *           "differences": [
                     *             {
                     *               "delta_tau_ci95_days": [
                     *                 -1.0084934741525868,
                     *                 1.0084934741525868
                     *               ],
                     *               "delta_tau_days": 0,
                     *               "delta_tau_stderr_days": 0.5145469417333455,
                     *               "fit_id": "0fcdf21410fa4a75a93cc74b2f911986",
                     *               "p_value": 1,
                     *               "z": 0
                     *             }
                     *           ],
                     *           "fits": [
                     *             {
                     *               "fit_id": "a1ff639e7a6f4fe5b79bea695a2dbaf8",
                     *               "n_fitted": 4,
                     *               "present": true,
                     *               "tau_ci95_days": [
                     *                 5.664479620852623,
                     *                 6.460545383699508
                     *               ],
                     *               "tau_days": 6.039046290174009,
                     *               "tau_stderr_days": 0.20089568641718175
                     *             },
                     *             {
                     *               "fit_id": "0fcdf21410fa4a75a93cc74b2f911986",
                     *               "n_fitted": 4,
                     *               "present": true,
                     *               "tau_ci95_days": [
                     *                 4.460277632445204,
                     *                 9.013799288895482
                     *               ],
                     *               "tau_days": 6.039046290174009,
                     *               "tau_stderr_days": 0.4737082207710863
                     *             }
                     *           ],
                     *           "label": "1"
                     *         }
                     *       ],
                     *       "reference_fit_id": "a1ff639e7a6f4fe5b79bea695a2dbaf8",
                     *       "summary_differences": [
                     *         {
                     *           "delta_tau_mean_days": 0,
                     *           "delta_tau_mean_stderr_days": null,
                     *           "delta_tau_weighted_days": 0,
                     *           "delta_tau_weighted_stderr_days": 0.5145469417333455,
                     *           "fit_id": "0fcdf21410fa4a75a93cc74b2f911986"
                     *         }
                     *       ],
                     *       "warnings": [
                     *         "Some compared fits are of the same dataset: their errors are positively correlated, so the standard error of a difference, taken as for independent fits, is larger than the true one (the differences' p-values are conservative)."
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["FitComparisonOut"];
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
            /** @description No stored fit of one of the fit_ids (the problem names fit_ids[k]) */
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    fit_spin_decay: {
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
                /**
                 * @example {
                 *       "intervals": [
                 *         {
                 *           "label": "6",
                 *           "omega1_deg_s": [
                 *             0.438,
                 *             0.212,
                 *             0.16
                 *           ],
                 *           "t0": "1986-11-11",
                 *           "t_days": [
                 *             0,
                 *             6,
                 *             8
                 *           ]
                 *         }
                 *       ],
                 *       "name": "interval 6"
                 *     }
                 */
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
                    /**
                     * @example {
                     *       "domain": {
                     *         "limited_by_max": "cos²β₀ ≥ 0.99",
                     *         "limited_by_min": "resonance l=1 (2.7)",
                     *         "omega_max_deg_s": 0.45847142857142875,
                     *         "omega_min_deg_s": 0.13323223427420655
                     *       },
                     *       "intervals": [
                     *         {
                     *           "aic": -31.78985261396398,
                     *           "bic": -33.59262803662776,
                     *           "chi2_p_value": null,
                     *           "chi2_reduced": null,
                     *           "ci_method": "profile-likelihood-F",
                     *           "covariance_deg_s_days": [
                     *             [
                     *               0.000019625361698061766,
                     *               -0.0004247840778292988
                     *             ],
                     *             [
                     *               -0.00042478407782929877,
                     *               0.03507605070660696
                     *             ]
                     *           ],
                     *           "durbin_watson": 2.631256474625959,
                     *           "excluded": [
                     *             false,
                     *             false,
                     *             false
                     *           ],
                     *           "fitted_deg_s": [
                     *             0.43838047759679466,
                     *             0.2088047828952237,
                     *             0.16306854195944598
                     *           ],
                     *           "label": "6",
                     *           "leverage": [
                     *             0.9926776585933773,
                     *             0.48359375826194234,
                     *             0.5237285831446802
                     *           ],
                     *           "message": "`ftol` termination condition is satisfied.",
                     *           "n_fitted": 3,
                     *           "n_points": 3,
                     *           "omega0_deg_s": 0.43838047759679466,
                     *           "omega0_stderr_deg_s": 0.004430052110084233,
                     *           "omega0_stderr_scaled_deg_s": null,
                     *           "omega0_tau_correlation": -0.5119812428919344,
                     *           "omega0_wald_ci95_deg_s": [
                     *             0.3820913284941417,
                     *             0.49466962669944764
                     *           ],
                     *           "omega1_deg_s": [
                     *             0.438,
                     *             0.212,
                     *             0.16
                     *           ],
                     *           "outside_domain": [
                     *             false,
                     *             false,
                     *             false
                     *           ],
                     *           "paper_sigma_deg_s": null,
                     *           "paper_tau_days": null,
                     *           "residuals_deg_s": [
                     *             -0.0003804775967946684,
                     *             0.003195217104776288,
                     *             -0.00306854195944598
                     *           ],
                     *           "respin_after_days": 9.634733523370668,
                     *           "respin_date": "1986-11-20T15:14:00.976419Z",
                     *           "runs_test_n_runs": 3,
                     *           "runs_test_p_value": 0.6666666666666667,
                     *           "sigma_deg_s": 0.002567107665914968,
                     *           "standardized_residuals": [
                     *             -0.9999985995305817,
                     *             0.9999998158125203,
                     *             -1.0000002212399235
                     *           ],
                     *           "success": true,
                     *           "t0": "1986-11-11T00:00:00Z",
                     *           "t_days": [
                     *             0,
                     *             6,
                     *             8
                     *           ],
                     *           "tau_ci95_days": [
                     *             6.141230264719812,
                     *             11.221057109616147
                     *           ],
                     *           "tau_ci95_scaled_days": null,
                     *           "tau_days": 8.089661043256053,
                     *           "tau_stderr_days": 0.18728601310991422,
                     *           "tau_stderr_scaled_days": null,
                     *           "tau_wald_ci95_days": [
                     *             5.709966616459585,
                     *             10.46935547005252
                     *           ],
                     *           "wald_method": "student-t",
                     *           "warnings": []
                     *         }
                     *       ],
                     *       "options": {
                     *         "excluded_points": [],
                     *         "lambda": 0.056,
                     *         "omega0_deg_s": 0.067,
                     *         "sigma_deg_s": null,
                     *         "threshold_deg_s": null
                     *       },
                     *       "summary": {
                     *         "chi2": null,
                     *         "dof": null,
                     *         "n_intervals": 1,
                     *         "p_value": null,
                     *         "paper_tau_mean_days": null,
                     *         "paper_tau_std_days": null,
                     *         "tau_mean_days": 8.089661043256053,
                     *         "tau_std_days": null,
                     *         "tau_weighted_days": 8.089661043256053,
                     *         "tau_weighted_stderr_days": 0.18728601310991425,
                     *         "warnings": [
                     *           "only one interval has a standard error: no χ² test of a common τ"
                     *         ]
                     *       }
                     *     }
                     */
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    list_jobs: {
        parameters: {
            query?: {
                kind?: ("design-map" | "satellite-simulation" | "monte-carlo" | "refit" | "watch-refit") | null;
                /** @description Items per page (1 to 500) */
                limit?: number;
                /** @description Items to skip (0 to 1,000,000,000) */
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
                    /**
                     * @example {
                     *       "items": [
                     *         {
                     *           "attempts": 1,
                     *           "cancel_requested": false,
                     *           "created_at": "2026-12-18T17:00:17.147329Z",
                     *           "created_by": "initial-admin",
                     *           "error": null,
                     *           "eta_s": 134.902012,
                     *           "finished_at": null,
                     *           "id": "ba04adc118824c4c97d14832141c47c8",
                     *           "kind": "design-map",
                     *           "name": null,
                     *           "params": {
                     *             "base": {
                     *               "a1": 2.5,
                     *               "a2": 2.5,
                     *               "burn_time_s": 25,
                     *               "c1": 0.9,
                     *               "c2": 0.3,
                     *               "centre_of_mass": null,
                     *               "delta0_rad": 0,
                     *               "delta_a": 0,
                     *               "delta_c": 0,
                     *               "g0": null,
                     *               "gamma0_rad": 0.1,
                     *               "m_delta_n_m": 0,
                     *               "phi0_rad": 0,
                     *               "psi0_rad": 0.1,
                     *               "r0_rad_s": 0,
                     *               "s0_rad": 0,
                     *               "sigma0_rad_s": 20,
                     *               "transverse_rate_rad_s": 1.1,
                     *               "transverse_rate_sign": 1
                     *             },
                     *             "candidates": [],
                     *             "cells_per_chunk": 4096,
                     *             "delta_a_range": [
                     *               0,
                     *               1
                     *             ],
                     *             "delta_c_range": [
                     *               0,
                     *               0.3
                     *             ],
                     *             "metric": "mean_theta2",
                     *             "n_a": 256,
                     *             "n_c": 256
                     *           },
                     *           "progress": {
                     *             "done": 6,
                     *             "total": 18
                     *           },
                     *           "result": null,
                     *           "started_at": "2026-12-18T17:00:17.475957Z",
                     *           "status": "running"
                     *         },
                     *         {
                     *           "attempts": 1,
                     *           "cancel_requested": false,
                     *           "created_at": "2026-12-18T17:00:08.565148Z",
                     *           "created_by": "initial-admin",
                     *           "error": null,
                     *           "eta_s": null,
                     *           "finished_at": "2026-12-18T17:00:09.024734Z",
                     *           "id": "96c626b081034144b9bf04879fa12aaf",
                     *           "kind": "design-map",
                     *           "name": null,
                     *           "params": {
                     *             "base": {
                     *               "a1": 2.5,
                     *               "a2": 2.5,
                     *               "burn_time_s": 25,
                     *               "c1": 0.9,
                     *               "c2": 0.3,
                     *               "centre_of_mass": null,
                     *               "delta0_rad": 0,
                     *               "delta_a": 0,
                     *               "delta_c": 0,
                     *               "g0": null,
                     *               "gamma0_rad": 0.1,
                     *               "m_delta_n_m": 0,
                     *               "phi0_rad": 0,
                     *               "psi0_rad": 0.1,
                     *               "r0_rad_s": 0,
                     *               "s0_rad": 0,
                     *               "sigma0_rad_s": 20,
                     *               "transverse_rate_rad_s": 1.1,
                     *               "transverse_rate_sign": 1
                     *             },
                     *             "candidates": [],
                     *             "cells_per_chunk": 4096,
                     *             "delta_a_range": [
                     *               0,
                     *               1
                     *             ],
                     *             "delta_c_range": [
                     *               0,
                     *               0.3
                     *             ],
                     *             "metric": "mean_theta2",
                     *             "n_a": 4,
                     *             "n_c": 3
                     *           },
                     *           "progress": {
                     *             "done": 2,
                     *             "total": 2
                     *           },
                     *           "result": null,
                     *           "started_at": "2026-12-18T17:00:08.800710Z",
                     *           "status": "succeeded"
                     *         }
                     *       ],
                     *       "total": 2
                     *     }
                     */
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    submit_job: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "kind": "design-map",
                 *       "params": {
                 *         "n_a": 4,
                 *         "n_c": 3
                 *       }
                 *     }
                 */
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
                    /**
                     * @example {
                     *       "id": "96c626b081034144b9bf04879fa12aaf",
                     *       "kind": "design-map",
                     *       "name": null,
                     *       "status": "queued"
                     *     }
                     */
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    get_job: {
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
                    /**
                     * @example {
                     *       "attempts": 1,
                     *       "cancel_requested": false,
                     *       "created_at": "2026-12-18T17:00:08.565148Z",
                     *       "created_by": "initial-admin",
                     *       "error": null,
                     *       "eta_s": null,
                     *       "finished_at": "2026-12-18T17:00:09.024734Z",
                     *       "id": "96c626b081034144b9bf04879fa12aaf",
                     *       "kind": "design-map",
                     *       "name": null,
                     *       "params": {
                     *         "base": {
                     *           "a1": 2.5,
                     *           "a2": 2.5,
                     *           "burn_time_s": 25,
                     *           "c1": 0.9,
                     *           "c2": 0.3,
                     *           "centre_of_mass": null,
                     *           "delta0_rad": 0,
                     *           "delta_a": 0,
                     *           "delta_c": 0,
                     *           "g0": null,
                     *           "gamma0_rad": 0.1,
                     *           "m_delta_n_m": 0,
                     *           "phi0_rad": 0,
                     *           "psi0_rad": 0.1,
                     *           "r0_rad_s": 0,
                     *           "s0_rad": 0,
                     *           "sigma0_rad_s": 20,
                     *           "transverse_rate_rad_s": 1.1,
                     *           "transverse_rate_sign": 1
                     *         },
                     *         "candidates": [],
                     *         "cells_per_chunk": 4096,
                     *         "delta_a_range": [
                     *           0,
                     *           1
                     *         ],
                     *         "delta_c_range": [
                     *           0,
                     *           0.3
                     *         ],
                     *         "metric": "mean_theta2",
                     *         "n_a": 4,
                     *         "n_c": 3
                     *       },
                     *       "progress": {
                     *         "done": 2,
                     *         "total": 2
                     *       },
                     *       "result": {
                     *         "candidates": [],
                     *         "constant_inertia": {
                     *           "metric_averaged": 0.14561728395061732,
                     *           "metric_full": 0.1356110419494555
                     *         },
                     *         "curves": null,
                     *         "grid": {
                     *           "criterion": [
                     *             [
                     *               0,
                     *               -0.16666666666666666,
                     *               -0.3333333333333333
                     *             ],
                     *             [
                     *               0.06666666666666667,
                     *               -0.09999999999999999,
                     *               -0.26666666666666666
                     *             ],
                     *             [
                     *               0.13333333333333333,
                     *               -0.033333333333333326,
                     *               -0.19999999999999998
                     *             ],
                     *             [
                     *               0.2,
                     *               0.033333333333333354,
                     *               -0.1333333333333333
                     *             ]
                     *           ],
                     *           "delta_a": [
                     *             0,
                     *             0.3333333333333333,
                     *             0.6666666666666666,
                     *             1
                     *           ],
                     *           "delta_c": [
                     *             0,
                     *             0.15,
                     *             0.3
                     *           ],
                     *           "metric_averaged": [
                     *             [
                     *               0.14561728395061732,
                     *               0.1595505145977736,
                     *               0.1755555555555556
                     *             ],
                     *             [
                     *               0.1405470452984563,
                     *               0.15374891437569504,
                     *               0.16888038548752837
                     *             ],
                     *             [
                     *               0.1357359232281189,
                     *               0.1482552236580907,
                     *               0.16257378338634115
                     *             ],
                     *             [
                     *               0.13116710058509,
                     *               0.143048668503214,
                     *               0.15660985599154448
                     *             ]
                     *           ],
                     *           "metric_full": [
                     *             [
                     *               0.1356110419494555,
                     *               0.1530878530091049,
                     *               0.1779911701184977
                     *             ],
                     *             [
                     *               0.1309574645061002,
                     *               0.1440897960137451,
                     *               0.16472940433977631
                     *             ],
                     *             [
                     *               0.12517437453930746,
                     *               0.1405655006814974,
                     *               0.15956712612178994
                     *             ],
                     *             [
                     *               0.12134126312739602,
                     *               0.13185176645991883,
                     *               0.15083297799653586
                     *             ]
                     *           ],
                     *           "region": [
                     *             [
                     *               "L",
                     *               "N",
                     *               "N"
                     *             ],
                     *             [
                     *               "D",
                     *               "N",
                     *               "N"
                     *             ],
                     *             [
                     *               "D",
                     *               "N",
                     *               "N"
                     *             ],
                     *             [
                     *               "D",
                     *               "D",
                     *               "N"
                     *             ]
                     *           ]
                     *         },
                     *         "inputs": {
                     *           "base": {
                     *             "a1": 2.5,
                     *             "a2": 2.5,
                     *             "burn_time_s": 25,
                     *             "c1": 0.9,
                     *             "c2": 0.3,
                     *             "centre_of_mass": null,
                     *             "delta0_rad": 0,
                     *             "delta_a": 0,
                     *             "delta_c": 0,
                     *             "g0": null,
                     *             "gamma0_rad": 0.1,
                     *             "m_delta_n_m": 0,
                     *             "phi0_rad": 0,
                     *             "psi0_rad": 0.1,
                     *             "r0_rad_s": 0,
                     *             "s0_rad": 0,
                     *             "sigma0_rad_s": 20,
                     *             "transverse_rate_rad_s": 1.1,
                     *             "transverse_rate_sign": 1
                     *           },
                     *           "candidates": [],
                     *           "cells_per_chunk": 4096,
                     *           "delta_a_range": [
                     *             0,
                     *             1
                     *           ],
                     *           "delta_c_range": [
                     *             0,
                     *             0.3
                     *           ],
                     *           "metric": "mean_theta2",
                     *           "n_a": 4,
                     *           "n_c": 3
                     *         },
                     *         "k": 5.555555555555555,
                     *         "kind": "design-map",
                     *         "line": {
                     *           "delta_a": [
                     *             0,
                     *             1.6666666666666665
                     *           ],
                     *           "delta_c": [
                     *             0,
                     *             0.3
                     *           ]
                     *         },
                     *         "message": "ok",
                     *         "metric": "mean_theta2",
                     *         "metric_unit": "rad²",
                     *         "n_failed_cells": 0,
                     *         "success": true
                     *       },
                     *       "started_at": "2026-12-18T17:00:08.800710Z",
                     *       "status": "succeeded"
                     *     }
                     */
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    cancel_job: {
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
                    /**
                     * @example {
                     *       "attempts": 1,
                     *       "cancel_requested": true,
                     *       "created_at": "2026-12-18T17:00:17.147329Z",
                     *       "created_by": "initial-admin",
                     *       "error": null,
                     *       "eta_s": 102.1572725,
                     *       "finished_at": null,
                     *       "id": "ba04adc118824c4c97d14832141c47c8",
                     *       "kind": "design-map",
                     *       "name": null,
                     *       "params": {
                     *         "base": {
                     *           "a1": 2.5,
                     *           "a2": 2.5,
                     *           "burn_time_s": 25,
                     *           "c1": 0.9,
                     *           "c2": 0.3,
                     *           "centre_of_mass": null,
                     *           "delta0_rad": 0,
                     *           "delta_a": 0,
                     *           "delta_c": 0,
                     *           "g0": null,
                     *           "gamma0_rad": 0.1,
                     *           "m_delta_n_m": 0,
                     *           "phi0_rad": 0,
                     *           "psi0_rad": 0.1,
                     *           "r0_rad_s": 0,
                     *           "s0_rad": 0,
                     *           "sigma0_rad_s": 20,
                     *           "transverse_rate_rad_s": 1.1,
                     *           "transverse_rate_sign": 1
                     *         },
                     *         "candidates": [],
                     *         "cells_per_chunk": 4096,
                     *         "delta_a_range": [
                     *           0,
                     *           1
                     *         ],
                     *         "delta_c_range": [
                     *           0,
                     *           0.3
                     *         ],
                     *         "metric": "mean_theta2",
                     *         "n_a": 256,
                     *         "n_c": 256
                     *       },
                     *       "progress": {
                     *         "done": 8,
                     *         "total": 18
                     *       },
                     *       "result": null,
                     *       "started_at": "2026-12-18T17:00:17.475957Z",
                     *       "status": "running"
                     *     }
                     */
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    get_job_figures: {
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
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /** @example {} */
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
            /** @description The job has not succeeded (queued, running, failed or cancelled) */
            409: {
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    get_job_report: {
        parameters: {
            query?: {
                /** @description Send as an attachment */
                download?: boolean;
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
                    /**
                     * @example <!DOCTYPE html>
                     *     <html lang="en"><head><meta charset="utf-8">
                     *     <meta http-equiv="Content-Security-Policy" content="default-src &#x27;none&#x27;; script-src &#x27;sha256-O24V1F27f8pb0glCkelh3cVHLNiHAJ5gCaVtq2aNch8=&#x27; &#x27;sha256-UxTkytnMHTKo4ojIRwXFeUJSPZF08UoTLj8Ep3ziNus=&#x27;; style-src &#x27;u
                     */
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
            /** @description The job has not succeeded (queued, running, failed or cancelled) */
            409: {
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    resubmit_job: {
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
                    /**
                     * @example {
                     *       "id": "6b46cf7d43f147dcbeab8ea48f7c5223",
                     *       "kind": "design-map",
                     *       "name": null,
                     *       "status": "queued"
                     *     }
                     */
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    list_job_kinds: {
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
                    /**
                     * @example {
                     *       "items": [
                     *         {
                     *           "kind": "design-map",
                     *           "params_schema": {
                     *             "description": "JSON Schema of the params",
                     *             "type": "object"
                     *           },
                     *           "summary": "Fig. 3 design map of the coaxial bodies on an n_a × n_c grid (up to 2^20 cells)"
                     *         },
                     *         {
                     *           "kind": "satellite-simulation",
                     *           "params_schema": {
                     *             "description": "JSON Schema of the params",
                     *             "type": "object"
                     *           },
                     *           "summary": "Full equations (1.1)-(1.2) of the satellite with the flywheel or the viscous-fluid damper, long runs (the body and answer of POST /orientation/simulate)"
                     *         },
                     *         {
                     *           "kind": "monte-carlo",
                     *           "params_schema": {
                     *             "description": "JSON Schema of the params",
                     *             "type": "object"
                     *           },
                     *           "summary": "Dispersion study: distribution of the nutation angle (coaxial) or of τ (satellite)"
                     *         },
                     *         {
                     *           "kind": "refit",
                     *           "params_schema": {
                     *             "description": "JSON Schema of the params",
                     *             "type": "object"
                     *           },
                     *           "summary": "Spin-decay fit (4.2) of many stored datasets with one set of options"
                     *         }
                     *       ]
                     *     }
                     */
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    applicability: {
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
                /**
                 * @example {
                 *       "lambda": 0.056,
                 *       "omega0_deg_s": 0.067
                 *     }
                 */
                "application/json": components["schemas"]["ApplicabilityRequest"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "cos2_min": 0.99,
                     *       "existence_limit_deg_s": 4.584714285714285,
                     *       "is_empty": false,
                     *       "limited_by": {
                     *         "max": "cos²β₀ ≥ 0.99",
                     *         "min": "resonance l=1 (2.7)"
                     *       },
                     *       "omega_max_deg_s": 0.45847142857142875,
                     *       "omega_max_over_omega0": 6.842857142857145,
                     *       "omega_min_deg_s": 0.13323223427420655,
                     *       "omega_min_over_omega0": 1.9885408100627844,
                     *       "p0_at_min_deg_s": 0.13128520788606574,
                     *       "resonances": [
                     *         {
                     *           "beta0_deg": 0.17874295088878125,
                     *           "condition": "(2.7)",
                     *           "kind": "natural frequency",
                     *           "l": 8,
                     *           "m": null,
                     *           "omega_deg_s": 0.014302694511499242,
                     *           "omega_over_omega0": 0.21347305241043643,
                     *           "p0_deg_s": 0.014093678099013867
                     *         },
                     *         {
                     *           "beta0_deg": 0.2042767385135567,
                     *           "condition": "(2.7)",
                     *           "kind": "natural frequency",
                     *           "l": 7,
                     *           "m": null,
                     *           "omega_deg_s": 0.016345854880092114,
                     *           "omega_over_omega0": 0.24396798328495695,
                     *           "p0_deg_s": 0.016106980174119996
                     *         },
                     *         {
                     *           "beta0_deg": 0.20792615732971165,
                     *           "condition": "(2.7)",
                     *           "kind": "natural frequency",
                     *           "l": 8,
                     *           "m": null,
                     *           "omega_deg_s": 0.016637873497723783,
                     *           "omega_over_omega0": 0.24832647011528033,
                     *           "p0_deg_s": 0.01639473129629567
                     *         },
                     *         {
                     *           "beta0_deg": 0.23763118208591044,
                     *           "condition": "(2.7)",
                     *           "kind": "natural frequency",
                     *           "l": 7,
                     *           "m": null,
                     *           "omega_deg_s": 0.01901480285481749,
                     *           "omega_over_omega0": 0.28380302768384313,
                     *           "p0_deg_s": 0.018736924733765876
                     *         }
                     *       ],
                     *       "warnings": []
                     *     }
                     */
                    "application/json": components["schemas"]["ApplicabilityOut"];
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    decay_law: {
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
                /**
                 * @example {
                 *       "damper": {
                 *         "r22_plus_r33_over_a": 1.7,
                 *         "type": "fluid"
                 *       },
                 *       "duration_days": 10,
                 *       "lambda": 0.056,
                 *       "n_points": 11,
                 *       "omega0_deg_s": 0.067,
                 *       "omega_initial_deg_s": 0.45
                 *     }
                 */
                "application/json": components["schemas"]["DecayLawRequest"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "applicability": {
                     *         "cos2_min": 0.99,
                     *         "existence_limit_deg_s": 4.584714285714285,
                     *         "is_empty": false,
                     *         "limited_by": {
                     *           "max": "cos²β₀ ≥ 0.99",
                     *           "min": "resonance l=1 (2.7)"
                     *         },
                     *         "omega_max_deg_s": 0.45847142857142875,
                     *         "omega_max_over_omega0": 6.842857142857145,
                     *         "omega_min_deg_s": 0.13323223427420655,
                     *         "omega_min_over_omega0": 1.9885408100627844,
                     *         "p0_at_min_deg_s": 0.13128520788606574,
                     *         "resonances": [
                     *           {
                     *             "beta0_deg": 0.17874295088878125,
                     *             "condition": "(2.7)",
                     *             "kind": "natural frequency",
                     *             "l": 8,
                     *             "m": null,
                     *             "omega_deg_s": 0.014302694511499242,
                     *             "omega_over_omega0": 0.21347305241043643,
                     *             "p0_deg_s": 0.014093678099013867
                     *           },
                     *           {
                     *             "beta0_deg": 0.2042767385135567,
                     *             "condition": "(2.7)",
                     *             "kind": "natural frequency",
                     *             "l": 7,
                     *             "m": null,
                     *             "omega_deg_s": 0.016345854880092114,
                     *             "omega_over_omega0": 0.24396798328495695,
                     *             "p0_deg_s": 0.016106980174119996
                     *           },
                     *           {
                     *             "beta0_deg": 0.20792615732971165,
                     *             "condition": "(2.7)",
                     *             "kind": "natural frequency",
                     *             "l": 8,
                     *             "m": null,
                     *             "omega_deg_s": 0.016637873497723783,
                     *             "omega_over_omega0": 0.24832647011528033,
                     *             "p0_deg_s": 0.01639473129629567
                     *           },
                     *           {
                     *             "beta0_deg": 0.23763118208591044,
                     *             "condition": "(2.7)",
                     *             "kind": "natural frequency",
                     *             "l": 7,
                     *             "m": null,
                     *             "omega_deg_s": 0.01901480285481749,
                     *             "omega_over_omega0": 0.28380302768384313,
                     *             "p0_deg_s": 0.018736924733765876
                     *           }
                     *         ],
                     *         "warnings": []
                     *       },
                     *       "damper_type": "fluid",
                     *       "evolution": null,
                     *       "fluid": {
                     *         "eps_alpha_per_s": 0.000001145327666150148,
                     *         "tau_days": 10.105469741230156
                     *       },
                     *       "flywheel": null,
                     *       "law": "exact-average",
                     *       "message": "closed form",
                     *       "omega_deg_s": [
                     *         0.44999999999999996,
                     *         0.4079550277326392,
                     *         0.36978138668921423,
                     *         0.3351372179118301
                     *       ],
                     *       "success": true,
                     *       "synchronous_limit_days": 12.344556017408411,
                     *       "t_days": [
                     *         0,
                     *         1,
                     *         2,
                     *         3
                     *       ],
                     *       "tau_days_local": [
                     *         10.203771479852046,
                     *         10.186120571010893,
                     *         10.171639032185839,
                     *         10.15975777617637
                     *       ],
                     *       "warnings": []
                     *     }
                     */
                    "application/json": components["schemas"]["DecayLawOut"];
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    decay_law_report: {
        parameters: {
            query?: {
                /** @description Send as an attachment */
                download?: boolean;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "damper": {
                 *         "r22_plus_r33_over_a": 1.7,
                 *         "type": "fluid"
                 *       },
                 *       "duration_days": 10,
                 *       "lambda": 0.056,
                 *       "n_points": 11,
                 *       "omega0_deg_s": 0.067,
                 *       "omega_initial_deg_s": 0.45
                 *     }
                 */
                "application/json": components["schemas"]["DecayLawRequest"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example <!DOCTYPE html>
                     *     <html lang="en"><head><meta charset="utf-8">
                     *     <meta http-equiv="Content-Security-Policy" content="default-src &#x27;none&#x27;; script-src &#x27;sha256-O24V1F27f8pb0glCkelh3cVHLNiHAJ5gCaVtq2aNch8=&#x27; &#x27;sha256-UxTkytnMHTKo4ojIRwXFeUJSPZF08UoTLj8Ep3ziNus=&#x27;; style-src &#x27;u
                     */
                    "text/html": string;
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    identify_damper: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "damper": {
                 *         "type": "fluid"
                 *       },
                 *       "free_parameter": "r22_plus_r33_over_a",
                 *       "lambda": 0.056,
                 *       "omega0_deg_s": 0.067,
                 *       "omega_range_deg_s": [
                 *         0.15,
                 *         0.42
                 *       ],
                 *       "tau_ci95_days": [
                 *         7.7,
                 *         10.9
                 *       ],
                 *       "tau_days": 8.5
                 *     }
                 */
                "application/json": components["schemas"]["IdentifyRequest"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "confidence_set": [
                     *         [
                     *           1.5817129487061643,
                     *           2.2390482001165184
                     *         ]
                     *       ],
                     *       "free_parameter": "r22_plus_r33_over_a",
                     *       "lambda": 0.056,
                     *       "law": "exact-average",
                     *       "message": "r22_plus_r33_over_a_s = 2.02831 reproduces τ = 734400 s (τ ∝ 1/r22_plus_r33_over_a_s: one solution)",
                     *       "omega0_deg_s": 0.067,
                     *       "omega_range_deg_s": [
                     *         0.15,
                     *         0.42
                     *       ],
                     *       "optimum": null,
                     *       "refined": false,
                     *       "solutions": [
                     *         {
                     *           "branch": "monotone",
                     *           "damper": {
                     *             "r22_plus_r33_over_a": 2.028314251870258,
                     *             "type": "fluid"
                     *           },
                     *           "interval": [
                     *             1.5817129487061643,
                     *             2.2390482001165184
                     *           ],
                     *           "value": 2.028314251870258
                     *         }
                     *       ],
                     *       "success": true,
                     *       "tau_ci95_days": [
                     *         7.7,
                     *         10.9
                     *       ],
                     *       "tau_days": 8.5,
                     *       "tau_reachable_days": [
                     *         0,
                     *         null
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["IdentifyOut"];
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
            /** @description No stored fit of that dataset_id and fit_id */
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    precession: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "lambda": 0.056,
                 *       "omega0_deg_s": 0.067,
                 *       "omega_deg_s": 0.3
                 *     }
                 */
                "application/json": components["schemas"]["PrecessionRequest"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "beta0_deg": 3.7518202208901803,
                     *       "cos2_beta0": 0.9957182830195681,
                     *       "existence_limit_deg_s": 4.584714285714285,
                     *       "exists": true,
                     *       "in_applicability_domain": true,
                     *       "omega_deg_s": 0.3,
                     *       "omega_over_omega0": 4.477611940298507,
                     *       "p0_deg_s": 0.2956158663883089,
                     *       "transverse_rate_deg_s": 0.06685640861185142
                     *     }
                     */
                    "application/json": components["schemas"]["PrecessionOut"];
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    get_orientation_preset: {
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
                    /**
                     * @example {
                     *       "damper": {
                     *         "axis": [
                     *           0,
                     *           1,
                     *           0
                     *         ],
                     *         "j_over_a": 0.043,
                     *         "kappa1_per_s": 0.02,
                     *         "kappa2_per_s2": 0,
                     *         "type": "flywheel"
                     *       },
                     *       "duration_days": 10,
                     *       "fluid_damper": {
                     *         "r22_plus_r33_over_a": 2.0210939482460306,
                     *         "r_over_a_s": null,
                     *         "type": "fluid"
                     *       },
                     *       "lambda": 0.056,
                     *       "n_points": 2001,
                     *       "notes": "λ = 0.056 and ω₀ = 0.067 deg/s are the paper's values for the Salyut-7 / Kosmos-1686 complex (§4); Ω(0) = 0.45 deg/s is about the rate after a spin-up, just inside the domain 0.13 ≤ |Ω| ≤ 0.46 deg/s of the exponential law. The flywheel has no spring (κ₂ = 0), so that (3.4) tends to the exponential law (3.1) with α = a/b² and τ = b²/(εa) = 2κ₁k/(εω₀²(n₂² + n₃²)), k = (4 − 3λ)/(4(1 − λ)); κ₁ = 0.02 1/s puts b = κ₁k ≈ 2.5 times the top of the domain, so the local τ changes by only about 15 % across it; its axis is transverse (n = Ox₂). J/A = 0.043 then gives τ = 8.0 days in the exponential limit, and the fit (4.2) to a 10-day run from 0.45 deg/s about 8.5 days, the paper's mean. The fluid damper's (R₂₂ + R₃₃)/A makes 1/(εα) of (3.1) exactly 8.5 days.",
                     *       "omega0_deg_s": 0.067,
                     *       "omega_initial_deg_s": 0.45,
                     *       "rtol": 1e-10
                     *     }
                     */
                    "application/json": components["schemas"]["OrientationPresetOut"];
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    required_moments: {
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
                /**
                 * @example {
                 *       "interval_days": 10,
                 *       "omega_initial_deg_s": 0.45,
                 *       "tau_days": 8.5
                 *     }
                 */
                "application/json": components["schemas"]["RequiredMomentsRequest"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "constant_deg_s_per_day": -0.031123567444653836,
                     *       "constant_largest_gap_at_days": 4.515336777044683,
                     *       "constant_largest_gap_deg_s": 0.044916288004766325,
                     *       "constant_n_m": null,
                     *       "interval_days": 10,
                     *       "linear_n_m_s": null,
                     *       "linear_per_day": 0.11764705882352941,
                     *       "omega_initial_deg_s": 0.45,
                     *       "tau_days": 8.5
                     *     }
                     */
                    "application/json": components["schemas"]["RequiredMomentsOut"];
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    required_moments_report: {
        parameters: {
            query?: {
                /** @description Send as an attachment */
                download?: boolean;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "interval_days": 10,
                 *       "omega_initial_deg_s": 0.45,
                 *       "tau_days": 8.5
                 *     }
                 */
                "application/json": components["schemas"]["RequiredMomentsRequest"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example <!DOCTYPE html>
                     *     <html lang="en"><head><meta charset="utf-8">
                     *     <meta http-equiv="Content-Security-Policy" content="default-src &#x27;none&#x27;; script-src &#x27;sha256-O24V1F27f8pb0glCkelh3cVHLNiHAJ5gCaVtq2aNch8=&#x27; &#x27;sha256-UxTkytnMHTKo4ojIRwXFeUJSPZF08UoTLj8Ep3ziNus=&#x27;; style-src &#x27;u
                     */
                    "text/html": string;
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    resonances: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "lambda": 0.056,
                 *       "omega0_deg_s": 0.067
                 *     }
                 */
                "application/json": components["schemas"]["ResonancesRequest"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "condition": "(2.7)",
                     *       "resonances": [
                     *         {
                     *           "beta0_deg": 0.17874295088878125,
                     *           "condition": "(2.7)",
                     *           "kind": "natural frequency",
                     *           "l": 8,
                     *           "m": null,
                     *           "omega_deg_s": 0.014302694511499242,
                     *           "omega_over_omega0": 0.21347305241043643,
                     *           "p0_deg_s": 0.014093678099013867
                     *         },
                     *         {
                     *           "beta0_deg": 0.2042767385135567,
                     *           "condition": "(2.7)",
                     *           "kind": "natural frequency",
                     *           "l": 7,
                     *           "m": null,
                     *           "omega_deg_s": 0.016345854880092114,
                     *           "omega_over_omega0": 0.24396798328495695,
                     *           "p0_deg_s": 0.016106980174119996
                     *         },
                     *         {
                     *           "beta0_deg": 0.20792615732971165,
                     *           "condition": "(2.7)",
                     *           "kind": "natural frequency",
                     *           "l": 8,
                     *           "m": null,
                     *           "omega_deg_s": 0.016637873497723783,
                     *           "omega_over_omega0": 0.24832647011528033,
                     *           "p0_deg_s": 0.01639473129629567
                     *         },
                     *         {
                     *           "beta0_deg": 0.23763118208591044,
                     *           "condition": "(2.7)",
                     *           "kind": "natural frequency",
                     *           "l": 7,
                     *           "m": null,
                     *           "omega_deg_s": 0.01901480285481749,
                     *           "omega_over_omega0": 0.28380302768384313,
                     *           "p0_deg_s": 0.018736924733765876
                     *         }
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["ResonancesOut"];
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    simulate_orientation: {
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
                /**
                 * @example {
                 *       "damper": {
                 *         "axis": [
                 *           0,
                 *           1,
                 *           0
                 *         ],
                 *         "j_over_a": 0.043,
                 *         "kappa1_per_s": 0.02,
                 *         "kappa2_per_s2": 0,
                 *         "type": "flywheel"
                 *       },
                 *       "duration_days": 1,
                 *       "lambda": 0.056,
                 *       "n_points": 201,
                 *       "omega0_deg_s": 0.067,
                 *       "omega_initial_deg_s": 0.45
                 *     }
                 */
                "application/json": components["schemas"]["SimulationRequest"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "across_resonance": null,
                     *       "applicability": {
                     *         "cos2_min": 0.99,
                     *         "existence_limit_deg_s": 4.584714285714285,
                     *         "is_empty": false,
                     *         "limited_by": {
                     *           "max": "cos²β₀ ≥ 0.99",
                     *           "min": "resonance l=1 (2.7)"
                     *         },
                     *         "omega_max_deg_s": 0.45847142857142875,
                     *         "omega_max_over_omega0": 6.842857142857145,
                     *         "omega_min_deg_s": 0.13323223427420655,
                     *         "omega_min_over_omega0": 1.9885408100627844,
                     *         "p0_at_min_deg_s": 0.13128520788606574,
                     *         "resonances": [
                     *           {
                     *             "beta0_deg": 0.17874295088878125,
                     *             "condition": "(2.7)",
                     *             "kind": "natural frequency",
                     *             "l": 8,
                     *             "m": null,
                     *             "omega_deg_s": 0.014302694511499242,
                     *             "omega_over_omega0": 0.21347305241043643,
                     *             "p0_deg_s": 0.014093678099013867
                     *           },
                     *           {
                     *             "beta0_deg": 0.2042767385135567,
                     *             "condition": "(2.7)",
                     *             "kind": "natural frequency",
                     *             "l": 7,
                     *             "m": null,
                     *             "omega_deg_s": 0.016345854880092114,
                     *             "omega_over_omega0": 0.24396798328495695,
                     *             "p0_deg_s": 0.016106980174119996
                     *           },
                     *           {
                     *             "beta0_deg": 0.20792615732971165,
                     *             "condition": "(2.7)",
                     *             "kind": "natural frequency",
                     *             "l": 8,
                     *             "m": null,
                     *             "omega_deg_s": 0.016637873497723783,
                     *             "omega_over_omega0": 0.24832647011528033,
                     *             "p0_deg_s": 0.01639473129629567
                     *           },
                     *           {
                     *             "beta0_deg": 0.23763118208591044,
                     *             "condition": "(2.7)",
                     *             "kind": "natural frequency",
                     *             "l": 7,
                     *             "m": null,
                     *             "omega_deg_s": 0.01901480285481749,
                     *             "omega_over_omega0": 0.28380302768384313,
                     *             "p0_deg_s": 0.018736924733765876
                     *           }
                     *         ],
                     *         "warnings": []
                     *       },
                     *       "averaged_deg_s": [
                     *         0.45,
                     *         0.44975749088784456,
                     *         0.44951507593093193,
                     *         0.44927275514152987
                     *       ],
                     *       "beta0_initial_deg": 5.632778436652978,
                     *       "beta_deg": [
                     *         5.632778436652978,
                     *         5.622543546432961,
                     *         5.619086500532646,
                     *         5.6236374227763894
                     *       ],
                     *       "closed_form_deg_s": [
                     *         0.45,
                     *         0.44975513361981384,
                     *         0.44951036582346593,
                     *         0.44926569661803273
                     *       ],
                     *       "damper_type": "flywheel",
                     *       "delta_deg": [
                     *         0,
                     *         -0.002650723516980993,
                     *         -0.0012448102775229689,
                     *         0.002479044219668842
                     *       ],
                     *       "evolution": null,
                     *       "fitted_tau_averaged_days": 9.145465747736642,
                     *       "fitted_tau_days": 9.142364221087544,
                     *       "invariant_drift": 8.843896656059846e-11,
                     *       "max_relative_deviation": 0.00003463839449703345,
                     *       "message": "The solver successfully reached the end of the integration interval.",
                     *       "n_samples_run": 2001,
                     *       "nfev": 21641,
                     *       "nsteps": 1443,
                     *       "omega1_deg_s": [
                     *         0.45,
                     *         0.4497727720149974,
                     *         0.449545220311126,
                     *         0.4493150807869909
                     *       ],
                     *       "omega1_trend_deg_s": [
                     *         null,
                     *         null,
                     *         null,
                     *         null
                     *       ],
                     *       "orientation_error_deg": [
                     *         5.632778436652978,
                     *         5.622544169261935,
                     *         5.619086637973271,
                     *         5.6236379674338615
                     *       ],
                     *       "p0_initial_deg_s": 0.4434237995824635,
                     *       "residual_deg_s": [
                     *         null,
                     *         null,
                     *         null,
                     *         null
                     *       ],
                     *       "success": true,
                     *       "synchronous_limit_days": 10.309481890911629,
                     *       "t_days": [
                     *         0,
                     *         0.005,
                     *         0.01,
                     *         0.015
                     *       ],
                     *       "tau_exponential_days": 7.990371423298263,
                     *       "tau_local_days": [
                     *         9.18683562579774,
                     *         9.185546402294205,
                     *         9.184258373894346,
                     *         9.182971539854135
                     *       ],
                     *       "warnings": []
                     *     }
                     */
                    "application/json": components["schemas"]["OrientationSimulationOut"];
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    orientation_simulation_report: {
        parameters: {
            query?: {
                /** @description Send as an attachment */
                download?: boolean;
            };
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "damper": {
                 *         "axis": [
                 *           0,
                 *           1,
                 *           0
                 *         ],
                 *         "j_over_a": 0.043,
                 *         "kappa1_per_s": 0.02,
                 *         "kappa2_per_s2": 0,
                 *         "type": "flywheel"
                 *       },
                 *       "duration_days": 1,
                 *       "lambda": 0.056,
                 *       "n_points": 201,
                 *       "omega0_deg_s": 0.067,
                 *       "omega_initial_deg_s": 0.45
                 *     }
                 */
                "application/json": components["schemas"]["SimulationRequest"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example <!DOCTYPE html>
                     *     <html lang="en"><head><meta charset="utf-8">
                     *     <meta http-equiv="Content-Security-Policy" content="default-src &#x27;none&#x27;; script-src &#x27;sha256-O24V1F27f8pb0glCkelh3cVHLNiHAJ5gCaVtq2aNch8=&#x27; &#x27;sha256-UxTkytnMHTKo4ojIRwXFeUJSPZF08UoTLj8Ep3ziNus=&#x27;; style-src &#x27;u
                     */
                    "text/html": string;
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    plan_respin: {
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
                /**
                 * @example {
                 *       "horizon_days": 30,
                 *       "n_samples": 2000,
                 *       "now": "1986-11-19T00:00:00Z",
                 *       "omega_now_deg_s": 0.44,
                 *       "tau_mean_days": 8.5,
                 *       "tau_std_days": 1.46
                 *     }
                 */
                "application/json": components["schemas"]["RespinPlanRequest"];
            };
        };
        responses: {
            /** @description Successful Response */
            200: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    /**
                     * @example {
                     *       "cadence_days": 7.815083429571602,
                     *       "confidence": 0.95,
                     *       "first_spinup_days": 7.555024756378963,
                     *       "forecast": {
                     *         "confidence": 0.95,
                     *         "lower_deg_s": [
                     *           0.44,
                     *           0.42917481206915764,
                     *           0.4186159529883753,
                     *           0.4083168703488632
                     *         ],
                     *         "median_deg_s": [
                     *           0.44,
                     *           0.4321473303892139,
                     *           0.424434807191058,
                     *           0.4168599292156904
                     *         ],
                     *         "t_days": [
                     *           0,
                     *           0.15,
                     *           0.3,
                     *           0.45
                     *         ],
                     *         "upper_deg_s": [
                     *           0.44,
                     *           0.43434564562141265,
                     *           0.42876395426039887,
                     *           0.42325399213840886
                     *         ]
                     *       },
                     *       "horizon_days": 30,
                     *       "message": "3 spin-up(s) within the horizon, the first after 7.56 d, then every 7.82 d: in each free interval |Ω| stays >= Ω_min with probability 0.95; over the horizon with probability 0.852",
                     *       "n_samples": 2000,
                     *       "n_spinups": 3,
                     *       "now": "1986-11-19T00:00:00Z",
                     *       "omega_max_deg_s": 0.45847142857142875,
                     *       "omega_min_deg_s": 0.13323223427420655,
                     *       "omega_now_deg_s": 0.44,
                     *       "omega_restored_deg_s": 0.45847142857142875,
                     *       "p_exit_between_spinups": [
                     *         0.0495,
                     *         0.0465,
                     *         0.0545,
                     *         0.009
                     *       ],
                     *       "p_exit_horizon": 0.148,
                     *       "p_exit_max": 0.0545,
                     *       "sample_steps": 422000,
                     *       "schedule": [
                     *         {
                     *           "after_days": 7.555024756378963,
                     *           "date": "1986-11-26T13:19:14.138951Z",
                     *           "delta_omega_mean_deg_s": 0.2808732590389677,
                     *           "p_exit_before": 0.0495,
                     *           "rate_after_deg_s": 0.45847142857142875,
                     *           "rate_before_deg_s": 0.17764036107670694,
                     *           "rate_before_low_deg_s": 0.13359210169143168
                     *         },
                     *         {
                     *           "after_days": 15.370108185950563,
                     *           "date": "1986-12-04T08:52:57.347266Z",
                     *           "delta_omega_mean_deg_s": 0.2782454153135203,
                     *           "p_exit_before": 0.0465,
                     *           "rate_after_deg_s": 0.45847142857142875,
                     *           "rate_before_deg_s": 0.18080876639076793,
                     *           "rate_before_low_deg_s": 0.13581621039641675
                     *         },
                     *         {
                     *           "after_days": 23.185191615522168,
                     *           "date": "1986-12-12T04:26:40.555581Z",
                     *           "delta_omega_mean_deg_s": 0.28036013172442126,
                     *           "p_exit_before": 0.0545,
                     *           "rate_after_deg_s": 0.45847142857142875,
                     *           "rate_before_deg_s": 0.17843174929621197,
                     *           "rate_before_low_deg_s": 0.13185350514841795
                     *         }
                     *       ],
                     *       "seed": 0,
                     *       "tau_distribution": "lognormal",
                     *       "tau_mean_days": 8.5,
                     *       "tau_model": "per-interval",
                     *       "tau_source": "explicit",
                     *       "tau_std_days": 1.46,
                     *       "total_delta_omega_deg_s": 0.8394788060769092,
                     *       "total_delta_omega_quantile_deg_s": 0.9182605267200208,
                     *       "warnings": []
                     *     }
                     */
                    "application/json": components["schemas"]["RespinPlanOut"];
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
            /** @description No stored fit of that dataset_id and fit_id */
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    replay: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "example": null,
                 *       "inputs": {
                 *         "excluded_points": [],
                 *         "intervals": [
                 *           {
                 *             "label": "1",
                 *             "omega1_deg_s": [
                 *               0.42,
                 *               0.35,
                 *               0.242,
                 *               0.22599999999999998
                 *             ],
                 *             "t0": "1986-10-01T00:00:00Z",
                 *             "t_days": [
                 *               0,
                 *               1,
                 *               3,
                 *               4
                 *             ]
                 *           }
                 *         ],
                 *         "lambda": 0.056,
                 *         "name": "first interval",
                 *         "omega0_deg_s": 0.067,
                 *         "sigma_deg_s": 0.005,
                 *         "threshold_deg_s": null
                 *       },
                 *       "kind": "spin-decay-fit"
                 *     }
                 */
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
                    /**
                     * @example {
                     *       "kind": "spin-decay-fit",
                     *       "result": {
                     *         "domain": {
                     *           "limited_by_max": "cos²β₀ ≥ 0.99",
                     *           "limited_by_min": "resonance l=1 (2.7)",
                     *           "omega_max_deg_s": 0.45847142857142875,
                     *           "omega_min_deg_s": 0.13323223427420655
                     *         },
                     *         "intervals": [
                     *           {
                     *             "aic": 8.089857388677956,
                     *             "bic": 6.8624461109177375,
                     *             "chi2_p_value": 0.003848489240582962,
                     *             "chi2_reduced": 5.560074612736837,
                     *             "ci_method": "profile-likelihood-chi2",
                     *             "covariance_deg_s_days": [
                     *               [
                     *                 0.00001856210870972328,
                     *                 -0.000566187023819764
                     *               ],
                     *               [
                     *                 -0.0005661870238197639,
                     *                 0.04035907682103062
                     *               ]
                     *             ],
                     *             "durbin_watson": 2.2590186239767163,
                     *             "excluded": [
                     *               false,
                     *               false,
                     *               false,
                     *               false
                     *             ],
                     *             "fitted_deg_s": [
                     *               0.41643357416598936,
                     *               0.352883474842144,
                     *               0.25339759637373854,
                     *               0.21472770178076325
                     *             ],
                     *             "label": "1",
                     *             "leverage": [
                     *               0.742484348388931,
                     *               0.3129150525387233,
                     *               0.40182703704714684,
                     *               0.5427735620251991
                     *             ],
                     *             "message": "`ftol` termination condition is satisfied.",
                     *             "n_fitted": 4,
                     *             "n_points": 4,
                     *             "omega0_deg_s": 0.41643357416598936,
                     *             "omega0_stderr_deg_s": 0.004308376574734766,
                     *             "omega0_stderr_scaled_deg_s": 0.010159070301744825,
                     *             "omega0_tau_correlation": -0.654147436890376,
                     *             "omega0_wald_ci95_deg_s": [
                     *               0.4079893112476732,
                     *               0.42487783708430554
                     *             ],
                     *             "omega1_deg_s": [
                     *               0.42,
                     *               0.35,
                     *               0.242,
                     *               0.22599999999999998
                     *             ],
                     *             "outside_domain": [
                     *               false,
                     *               false,
                     *               false,
                     *               false
                     *             ],
                     *             "paper_sigma_deg_s": null,
                     *             "paper_tau_days": null,
                     *             "residuals_deg_s": [
                     *               0.0035664258340106555,
                     *               -0.0028834748421440173,
                     *               -0.011397596373738552,
                     *               0.011272298219236733
                     *             ],
                     *             "respin_after_days": 6.8822978612352115,
                     *             "respin_date": "1986-10-07T21:10:30.535211Z",
                     *             "runs_test_n_runs": 3,
                     *             "runs_test_p_value": 1,
                     *             "sigma_deg_s": 0.008336721937261099,
                     *             "standardized_residuals": [
                     *               1.4055987994852819,
                     *               -0.69573034372612,
                     *               -2.9473375632406755,
                     *               3.334086003535358
                     *             ],
                     *             "success": true,
                     *             "t0": "1986-10-01T00:00:00Z",
                     *             "t_days": [
                     *               0,
                     *               1,
                     *               3,
                     *               4
                     *             ],
                     *             "tau_ci95_days": [
                     *               5.664479620852623,
                     *               6.460545383699508
                     *             ],
                     *             "tau_ci95_scaled_days": [
                     *               4.460277632445205,
                     *               9.013799288895482
                     *             ],
                     *             "tau_days": 6.039046290174009,
                     *             "tau_stderr_days": 0.20089568641718175,
                     *             "tau_stderr_scaled_days": 0.4737082207710861,
                     *             "tau_wald_ci95_days": [
                     *               5.6452979801468794,
                     *               6.432794600201138
                     *             ],
                     *             "wald_method": "normal",
                     *             "warnings": [
                     *               "the χ² test rejects the stated measurement sigma at the 1% level (χ²ᵣ = 5.56 on 2 degrees of freedom, p = 0.0038): the error bars and the interval that take it as exact are too narrow; those with σ·√χ²ᵣ do not"
                     *             ]
                     *           }
                     *         ],
                     *         "options": {
                     *           "excluded_points": [],
                     *           "lambda": 0.056,
                     *           "omega0_deg_s": 0.067,
                     *           "sigma_deg_s": 0.005,
                     *           "threshold_deg_s": null
                     *         },
                     *         "summary": {
                     *           "chi2": null,
                     *           "dof": null,
                     *           "n_intervals": 1,
                     *           "p_value": null,
                     *           "tau_mean_days": 6.039046290174009,
                     *           "tau_std_days": null,
                     *           "tau_weighted_days": 6.039046290174009,
                     *           "tau_weighted_stderr_days": 0.20089568641718175,
                     *           "warnings": [
                     *             "only one interval has a standard error: no χ² test of a common τ"
                     *           ]
                     *         }
                     *       }
                     *     }
                     */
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    list_tokens: {
        parameters: {
            query?: {
                /** @description Items per page (1 to 1000) */
                limit?: number;
                /** @description Items to skip (0 to 1,000,000,000) */
                offset?: number;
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
                    /**
                     * @example {
                     *       "items": [
                     *         {
                     *           "active": true,
                     *           "created_at": "2026-12-18T16:59:25.898174Z",
                     *           "id": "47699db5f098466bad035f3426f68370",
                     *           "last_used_at": "2026-12-18T17:02:02.524573Z",
                     *           "name": "initial-admin",
                     *           "revoked_at": null,
                     *           "role": "admin"
                     *         },
                     *         {
                     *           "active": true,
                     *           "created_at": "2026-12-18T17:00:15.861321Z",
                     *           "id": "23beae5a187e4fa9acabfd03d08ea822",
                     *           "last_used_at": null,
                     *           "name": "spare",
                     *           "revoked_at": null,
                     *           "role": "viewer"
                     *         }
                     *       ]
                     *     }
                     */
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
            /** @description Invalid input (problem+json naming the field, line, column or limit) */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    create_token: {
        parameters: {
            query?: never;
            header?: never;
            path?: never;
            cookie?: never;
        };
        requestBody: {
            content: {
                /**
                 * @example {
                 *       "name": "pipeline",
                 *       "role": "analyst"
                 *     }
                 */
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
                    /**
                     * @example {
                     *       "active": true,
                     *       "created_at": "2026-12-18T17:02:05.556254Z",
                     *       "id": "1e28b657c03f43e291336157d2fd63c4",
                     *       "last_used_at": null,
                     *       "name": "pipeline",
                     *       "revoked_at": null,
                     *       "role": "analyst",
                     *       "token": "…the bearer token, shown only here…"
                     *     }
                     */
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    revoke_token: {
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
                    /**
                     * @example {
                     *       "active": false,
                     *       "created_at": "2026-12-18T17:00:15.861321Z",
                     *       "id": "23beae5a187e4fa9acabfd03d08ea822",
                     *       "last_used_at": null,
                     *       "name": "spare",
                     *       "revoked_at": "2026-12-18T17:02:05.585250Z",
                     *       "role": "viewer"
                     *     }
                     */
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    list_watches: {
        parameters: {
            query?: {
                /** @description Include the τ trend as plotly figure JSON */
                figures?: boolean;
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
                    /**
                     * @example {
                     *       "alert_horizon_days": 2,
                     *       "computed_at": "2026-12-18T17:02:02.602806Z",
                     *       "items": [
                     *         {
                     *           "dataset_id": "3f54015b7f364b84ac321194beaa2e59",
                     *           "latest": {
                     *             "computed_at": "2026-12-18T17:00:15.829654Z",
                     *             "confidence": 0.9,
                     *             "interval_label": "1",
                     *             "last_measurement_at": "1986-10-07T00:00:00Z",
                     *             "n_points": 6,
                     *             "n_spinups_in_horizon": 4,
                     *             "omega0_deg_s": 0.40713522148837,
                     *             "omega1_deg_s": 0.17731214099913328,
                     *             "omega1_measured_deg_s": 0.198,
                     *             "respin_due_at": "1986-10-08T06:55:41.856617Z",
                     *             "respin_interval": [
                     *               "1986-10-08T01:49:26.242543Z",
                     *               "1986-10-10T04:30:45.278082Z"
                     *             ],
                     *             "respin_median_at": "1986-10-09T01:20:51.311152Z",
                     *             "revision": 2,
                     *             "sigma_deg_s": 0.015586694895631567,
                     *             "tau_ci95_days": [
                     *               5.605552855635175,
                     *               9.937305973458963
                     *             ],
                     *             "tau_days": 7.218186811505021,
                     *             "threshold_deg_s": 0.13323223427420655,
                     *             "warnings": []
                     *           },
                     *           "n_refits": 2,
                     *           "name": "first interval",
                     *           "respin_due_in_days": -14681.421073451264,
                     *           "respin_interval_in_days": [
                     *             -14681.633754169712,
                     *             -14679.521728295416
                     *           ],
                     *           "status": "overdue",
                     *           "tau_trend": [
                     *             {
                     *               "current": true,
                     *               "interval_label": "1",
                     *               "last_measurement_at": "1986-10-07T00:00:00Z",
                     *               "n_points": 6,
                     *               "tau_ci95_days": [
                     *                 5.605552855635175,
                     *                 9.937305973458963
                     *               ],
                     *               "tau_days": 7.218186811505021
                     *             }
                     *           ],
                     *           "tau_trend_figure": null
                     *         }
                     *       ]
                     *     }
                     */
                    "application/json": components["schemas"]["WatchList"];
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    whoami: {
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
                    /**
                     * @example {
                     *       "name": "initial-admin",
                     *       "role": "admin",
                     *       "token_id": "47699db5f098466bad035f3426f68370"
                     *     }
                     */
                    "application/json": components["schemas"]["Identity"];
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
            /** @description Retry after the Retry-After seconds: too many changes or computations at once, or the database is unavailable */
            503: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/problem+json": components["schemas"]["Problem"];
                };
            };
        };
    };
    healthz: {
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
                    /**
                     * @example {
                     *       "status": "ok",
                     *       "version": "0.1.0"
                     *     }
                     */
                    "application/json": {
                        [key: string]: string;
                    };
                };
            };
        };
    };
    readyz: {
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
                    /**
                     * @example {
                     *       "checks": {
                     *         "database": "ok",
                     *         "workers": "ok"
                     *       },
                     *       "status": "ready"
                     *     }
                     */
                    "application/json": unknown;
                };
            };
        };
    };
}
