/**
 * Names for the schema's types the screens use (`components["schemas"]`, generated from the
 * server's OpenAPI schema by `make api-types`). Answers (`…-Output`) have every field the
 * server always sends; request bodies (`…-Input`) leave defaulted fields optional.
 */

import type { components } from "./schema";

type S = components["schemas"];
export type App = S["AppOut"];
export type Device = S["DeviceOut"];
export type Unit = S["UnitOut"];
export type Algorithm = S["AlgorithmInfo"];
export type UnitAlgorithms = S["UnitAlgorithmsOut"];
export type FileListing = S["FileListing"];
export type Session = S["SessionOut"];
export type Spikes = S["SpikesOut"];
export type Signal = S["SignalOut"];
export type Job = S["JobOut"];
export type CalibrationSet = S["CalibrationSetOut"];
export type CalibrationEntry = S["CalibrationEntryOut"];
export type WorkspaceEntry = S["WorkspaceEntry"];
export type FigureExport = S["FigureExportRequest"];
export type ReadoutResponse = S["ReadoutOut"];
export type DataExport = S["DataExportRequest"];
export type GaitAlgorithm = S["GaitAlgorithmOut"];
export type GaitSummary = S["GaitSummaryOut"];
export type GaitTable = S["GaitTableOut"];
export type SummaryLine = S["SummaryLineOut"];
export type SideStats = S["SideStatsOut"];
export type GaitCycle = S["GaitCycleOut"];
export type GaitParameter = S["GaitParameterOut"];
export type GaitEntry = S["GaitEntryOut"];
export type GaitExport = S["GaitExportRequest"];
export type Study = S["StudyOut"];
export type StudyRecording = S["StudyRecordingOut"];
export type StudyValue = S["StudyValueOut"];
/** The tables of a gait result (`GET .../gait/tables/{name}`). */
export type GaitTableName = "strides" | "events" | "bouts" | "turns" | "episodes";
export type SerialPorts = S["PortsOut"];
export type GaitWatchInfo = S["GaitWatchInfoOut"];
export type CardRecording = S["CardRecordingOut"];
export type DeviceClock = S["ClockOut"];
export type DownloadProgress = S["DownloadProgressOut"];
export type EditorChoices = S["EditorChoicesOut"];
export type Sample = S["SampleOut"];
export type SniffResult = S["SniffResult"];
export type SniffedColumn = S["SniffedColumn"];
/** A device draft as the editor edits and sends it (an answer's draft fits it too). */
export type DeviceDraft = S["DeviceDraft-Input"];
export type DraftColumn = S["DraftColumn-Input"];
export type DraftUnit = S["DraftUnit-Input"];
export type DraftPreview = S["DraftOut"];
export type NormativeSet = S["NormativeSetOut"];
export type ReportSession = S["ReportSessionOut"];
export type ReportRequest = S["ReportRequest"];
export type ReportPreview = S["ReportPreviewOut"];
export type PatientFields = S["PatientInfo"];

/** A processing configuration as the library resolves it (`POST .../plan`: every unit's
 * algorithms and parameters written out). */
export type ProcessingConfig = S["ProcessingConfig-Output"];
/** The figure layout (`gaitscope.layout.Layout`) as the server gives it back. */
export type Layout = S["Layout-Output"];
/** What the app asks for: any part of a configuration (the rest comes from the defaults). */
export type ConfigRequest = S["ProcessingConfig-Input"];


// -- calibration (`/api/calibrate`)
export type Procedure = S["ProcedureOut"];
export type ParamGroup = S["ParamGroupOut"];
export type CalibrateOptions = S["CalibrateOptionsOut"];
/** Units each procedure can calibrate, by procedure name. */
export type ProcedureUnits = Record<string, string[]>;
export type CalRecording = S["CalRecordingOut"];
export type CalUnit = S["CalUnitOut"];
export type FitRequest = S["FitRequest"];
export type FitResult = S["FitOut"];
export type FieldChoice = S["FieldChoice"];
export type FieldResult = S["FieldOut"];
export type Interval = S["IntervalOut"];
export type SeriesData = S["SeriesOut"];
export type Parameter = S["ParameterOut"];
export type Fact = S["FactOut"];
export type Cloud = S["CloudOut"];
export type PointCloud = S["PointCloudOut"];
export type Coverage = S["CoverageOut"];
export type Verdict = S["VerdictOut"];
export type WritableSet = S["WritableSetOut"];
export type SaveTarget = S["SaveTarget"];
export type SaveDiff = S["SaveDiffOut"];
export type FileDiff = S["FileDiffOut"];
export type Saved = S["SavedOut"];
export type IntervalKind = Interval["kind"];
