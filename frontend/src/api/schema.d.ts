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
         * @description The database answers.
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
        /** HTTPValidationError */
        HTTPValidationError: {
            /** Detail */
            detail?: components["schemas"]["ValidationError"][];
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
        /** ValidationError */
        ValidationError: {
            /** Context */
            ctx?: Record<string, never>;
            /** Input */
            input?: unknown;
            /** Location */
            loc: (string | number)[];
            /** Message */
            msg: string;
            /** Error Type */
            type: string;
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
            /** @description Validation Error */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["HTTPValidationError"];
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
            /** @description Validation Error */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["HTTPValidationError"];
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
            /** @description Validation Error */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["HTTPValidationError"];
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
            /** @description Validation Error */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["HTTPValidationError"];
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
            /** @description Validation Error */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["HTTPValidationError"];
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
            /** @description Validation Error */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["HTTPValidationError"];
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
            /** @description Validation Error */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["HTTPValidationError"];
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
            /** @description Validation Error */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["HTTPValidationError"];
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
            /** @description Validation Error */
            422: {
                headers: {
                    [name: string]: unknown;
                };
                content: {
                    "application/json": components["schemas"]["HTTPValidationError"];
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
                    "application/json": {
                        [key: string]: string;
                    };
                };
            };
        };
    };
}
