interface ReportButtonProps {
  /** The report is being prepared: the button says so and is disabled. */
  readonly busy: boolean;
  /** Disabled for another reason too; by default only while busy. */
  readonly disabled?: boolean;
  readonly testId: string;
  /** What the button says while idle. */
  readonly label?: string;
  readonly onClick: () => void;
}

/** The button that downloads the server's HTML report of what is on screen. */
export function ReportButton(props: ReportButtonProps) {
  const { busy, disabled = busy, testId, label = "Download report", onClick } = props;
  return (
    <button
      type="button"
      class="button secondary"
      disabled={disabled}
      data-testid={testId}
      onClick={onClick}
    >
      {busy ? "Preparing report…" : label}
    </button>
  );
}
