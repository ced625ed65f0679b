namespace RosSharp.MessageGeneration.Tool;

/// <summary>A definition file to generate from, and the ROS package it belongs to.</summary>
/// <param name="FullPath">The file's absolute path, to read it and to tell two spellings of one file apart.</param>
/// <param name="DisplayPath">The path as the user gave it (joined with what was found under it), which errors name.</param>
/// <param name="Package">The ROS package name.</param>
internal sealed record DefinitionSource(string FullPath, string DisplayPath, string Package);
