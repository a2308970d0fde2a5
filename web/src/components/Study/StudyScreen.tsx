import { useState } from "react";
import { api, type StudyRecording } from "../../api/client";
import { cohortChoice, filtered } from "../../lib/study";
import { useAnalysis } from "../../state/analysisContext";
import { useFail } from "../../state/errors";
import { ValueBoxPlot, ValueScatter } from "./CohortPlots";
import { StudyFilters } from "./StudyFilters";
import { StudyRun } from "./StudyRun";
import { StudyTable } from "./StudyTable";
import "./study.css";

/** The study screen: running it, counts per status, filters by manifest columns, the
 * recordings with their status, error and summary values, and the cohort plots of those shown. */
export function StudyScreen() {
  const { state, dispatch, open } = useAnalysis();
  const fail = useFail();
  const [busy, setBusy] = useState(false);
  if (!state.study) return null;
  const { data: study, filters, plots } = state.study;
  const shown = filtered(study, filters);
  const chosen = cohortChoice(study, plots);
  const openRecording = (rec: StudyRecording) => {
    if (rec.path === null) return;
    setBusy(true);
    api.loadFile(study.root, rec.path).then(
      (session) => {
        setBusy(false);
        open(session);
      },
      (e: Error) => {
        setBusy(false);
        fail(e.message);
      },
    );
  };
  const refresh = () =>
    api.openStudy(study.root, study.path).then((data) => dispatch({ type: "studyRefreshed", study: data }), (e: Error) => fail(e.message));
  return (
    <section className="study" aria-label="Study">
      <header className="study-head">
        <h2>Study: {study.name}</h2>
        <span className="hint">
          {study.path} · results in {study.results} · {shown.length} of {study.recordings.length} recordings shown
        </span>
        <button onClick={() => dispatch({ type: "studyClosed" })}>Close study</button>
      </header>
      <StudyRun study={study} onEnded={refresh} />
      <StudyFilters study={study} filters={filters} onChange={(column, values) => dispatch({ type: "studyFiltered", column, values })} />
      <div className="cohort-plots">
        <ValueBoxPlot study={study} recordings={shown} name={chosen.box} onChoose={(value) => dispatch({ type: "studyPlotted", plot: "box", value })} />
        <ValueScatter study={study} recordings={shown} x={chosen.x} y={chosen.y} onChoose={(plot, value) => dispatch({ type: "studyPlotted", plot, value })} />
      </div>
      <StudyTable study={study} recordings={shown} plotted={[chosen.box, chosen.y, chosen.x]} busy={busy} onOpen={openRecording} />
      {busy && <p role="status">Reading the recording…</p>}
    </section>
  );
}
