import { createContext, useCallback, useContext, useEffect, useEffectEvent, useLayoutEffect, useReducer, type Dispatch, type ReactNode } from "react";
import { api, type ConfigRequest, type Job, type ProcessingConfig, type Session } from "../api/client";
import { useProcessingJob } from "../hooks/useProcessingJob";
import { useScreenHistory } from "../hooks/useScreenHistory";
import { useSignalLists } from "../hooks/useSignalLists";
import { parseLayout } from "../lib/layout";
import { initialState, reducer, type Action, type AnalysisState } from "./analysis";
import { useFail } from "./errors";
import type { Screen } from "./flow";
import { savedState, savedStudy, toSaved, toSavedStudy } from "./persist";
import { useServer } from "./server";

export const SESSION_GONE =
  "The recording that was open before the page was reloaded is no longer loaded on the server (was it restarted?): load it again.";

export const STUDY_GONE = "The study that was open before the page was reloaded could not be read again";

export interface Analysis {
  state: AnalysisState;
  dispatch: Dispatch<Action>;
  /** Show a recording the server has just read (or a workspace: processed straight away). */
  open: (session: Session) => void;
  /** Process the recording; `next` is shown when done, `back` when it stops. */
  run: (config: ConfigRequest, next: Screen, back: Screen) => void;
  job: Job | null;
  cancel: () => void;
}

const AnalysisContext = createContext<Analysis | null>(null);

/**
 * The analysis in progress for the whole window: the state (a reducer), the processing job,
 * the signal lists asked of the server, a reload's restore, and the browser's history.
 */
export function AnalysisProvider({ children }: { children: ReactNode }) {
  const fail = useFail();
  const { app, setDeviceId } = useServer();
  const [state, dispatch] = useReducer(reducer, true, initialState);
  const processing = useProcessingJob();
  const { reset: resetJob, start: startJob, cancel: cancelJob } = processing;
  const sessionId = state.session?.id;

  const run = useCallback(
    (config: ConfigRequest, next: Screen, back: Screen, id: string | undefined = sessionId) => {
      if (id === undefined) return;
      dispatch({ type: "processing", next, back });
      startJob(id, config, {
        onDone: () =>
          api.signals(id).then(
            (signals) => dispatch({ type: "processed", signals }),
            (e: Error) => fail(e.message),
          ),
        onFailed: (message) => {
          fail(message);
          dispatch({ type: "processingStopped", cancelled: false });
        },
        onCancelled: () => dispatch({ type: "processingStopped", cancelled: true }),
        onNotStarted: (message) => {
          fail(message);
          dispatch({ type: "processingStopped", cancelled: false });
        },
        onError: fail,
      });
    },
    [sessionId, startJob, fail],
  );

  const open = useCallback(
    (session: Session) => {
      resetJob();
      setDeviceId(session.device);
      if (session.workspace_config && session.workspace_layout) {
        let layout;
        try {
          layout = parseLayout(session.workspace_layout);
        } catch (e) {
          fail((e as Error).message);
          return;
        }
        const config = session.workspace_config as ProcessingConfig;
        dispatch({ type: "workspaceOpened", session, config, layout });
        run(config, "results", "units", session.id);
        return;
      }
      api.spikes(session.id).then(
        (spikes) => dispatch({ type: "opened", session, spikes }),
        (e: Error) => fail(e.message),
      );
    },
    [resetJob, setDeviceId, run, fail],
  );

  // Start-up: the session (and the study) of the page before a reload, else the command line's recording.
  const startUp = useEffectEvent(async (initial: Session | null | undefined) => {
    const study = await reopenStudy();
    const saved = savedState.read();
    if (saved) {
      try {
        const session = await api.session(saved.sessionId);
        const processed = saved.processed && session.processed;
        const [spikes, signals] = await Promise.all([api.spikes(session.id), processed ? api.signals(session.id) : []]);
        setDeviceId(session.device);
        dispatch({ type: "restored", saved: { ...saved, processed }, session, spikes, signals, study: study?.study });
        return;
      } catch {
        dispatch({ type: "notice", message: SESSION_GONE });
      }
    }
    dispatch({ type: "started", study: study?.study, showStudy: study?.shown });
    if (initial) open(initial);
  });
  const reopenStudy = async () => {
    const kept = savedStudy.read();
    if (!kept) return null;
    try {
      const data = await api.openStudy(kept.root, kept.path);
      return { study: { data, filters: kept.filters, plots: kept.plots }, shown: kept.shown };
    } catch (e) {
      dispatch({ type: "notice", message: `${STUDY_GONE} (${(e as Error).message})` });
      return null;
    }
  };
  useEffect(() => {
    if (app) void startUp(app.initial_session);
  }, [app]);

  // Kept in the commit that shows the change (a layout effect), so that a reload right after
  // it, before a passive effect would have run, still finds it.
  useLayoutEffect(() => {
    if (state.starting) return;
    savedState.write(toSaved(state));
    savedStudy.write(toSavedStudy(state));
  }, [state]);

  const onNavigate = (screen: Screen) => {
    if (state.screen === "processing") cancelJob(fail);
    else dispatch({ type: "navigated", screen });
  };
  useScreenHistory(state.screen, state.starting, onNavigate);
  useSignalLists(state, dispatch, app?.pipeline_available ?? true, fail);

  const value: Analysis = {
    state,
    dispatch,
    open,
    run: (config, next, back) => run(config, next, back),
    job: processing.job,
    cancel: () => cancelJob(fail),
  };
  return <AnalysisContext value={value}>{children}</AnalysisContext>;
}

export function useAnalysis(): Analysis {
  const value = useContext(AnalysisContext);
  if (!value) throw new Error("useAnalysis outside AnalysisProvider");
  return value;
}
