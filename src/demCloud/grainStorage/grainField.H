/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | efaDemFoam: CFD-DEM of the Erosion Function
   \\    /   O peration     | Apparatus, built on OpenFOAM v1912
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of efaDemFoam, distributed under the terms of the GNU
    General Public License version 3 or later (see LICENSE), as OpenFOAM.

Class
    Foam::grainFieldBase
    Foam::grainField

Group
    grpDemCloud

Description
    One per-grain field of a grainStorage: a DynamicList<Type> (so that
    the force loops index it as before: x_[i]) that registers itself with
    its storage when constructed. The storage then appends, compacts,
    reorders, reads, writes, gathers and checks it with every other field
    it holds, so a new per-grain field is one declaration in the storage
    class:
    \verbatim
        grainField<scalar> d_{*this, "d", grainFieldBase::positive, "diameter"};
    \endverbatim

    Options (bitwise or):
    - restart: written into <time>/lagrangian/<cloud>/<name> and read back
      (a field without it is derived, recomputed by the storage);
    - positive: a value must be finite and > 0 (scalars);
    - index: a value must be in [0, nIndex) (labels; nIndex given to the
      check, e.g. the number of materials).
    Every restart value must be finite (NaN or Inf is refused). A bool
    field is written and read as 0/1 labels (any other value is refused).

Usage
    \table
        Argument | Description                                  | Default
        storage  | the grainStorage the field registers with    |
        name     | file name of the field (restart) or its label |
        options  | restart, positive, index                     | restart
        what     | name of a value in the error messages        | "a value"
    \endtable

    Include grainStorage.H, not this file (it defines the templates once
    grainStorage is complete).

SourceFiles
    grainField.C

\*---------------------------------------------------------------------------*/

#ifndef grainField_H
#define grainField_H

#include "DynamicList.H"
#include "vector.H"
#include "fileName.H"
#include "Istream.H"
#include "Ostream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class Time;
class grainStorage;

/*---------------------------------------------------------------------------*\
                       Class grainFieldBase Declaration
\*---------------------------------------------------------------------------*/

class grainFieldBase
{
public:

    //- Options of a field (bitwise or)
    enum option : unsigned
    {
        derived = 0,
        restart = 1,
        positive = 2,
        index = 4
    };


protected:

    // Protected Data

        //- The storage the field is registered with
        const grainStorage& storage_;

        //- File name (restart) or label
        const word name_;

        //- Options
        const unsigned options_;

        //- Name of a value in the error messages
        const string what_;


public:

    // Constructors

        //- Construct and register with the storage
        grainFieldBase
        (
            grainStorage& storage,
            const word& name,
            const unsigned options,
            const string& what
        );

        //- No copy construct (the storage holds its address)
        grainFieldBase(const grainFieldBase&) = delete;


    //- Destructor
    virtual ~grainFieldBase() = default;


    // Member Functions

        //- File name or label
        const word& name() const { return name_; }

        //- Written and read back?
        bool isRestart() const { return options_ & restart; }

        //- Number of grains
        virtual label nGrains() const = 0;

        //- Append one grain with the value zero
        virtual void appendZero() = 0;

        //- Keep the grains kept (ascending storage indices), in order
        virtual void compact(const labelUList& kept) = 0;

        //- Reorder: new value k = old value order[k]
        virtual void reorder(const labelUList& order) = 0;

        //- Append the values of the same field of another storage
        virtual void appendFrom(const grainFieldBase& other) = 0;

        //- Take the values of the same field of another storage
        virtual void transferFrom(grainFieldBase& other) = 0;

        //- Remove every grain
        virtual void clearGrains() = 0;

        //- Read the file dir/name_ (FatalIOError if it is missing, cannot
        //  be parsed or, for n >= 0, does not have n entries)
        virtual void readFile
        (
            const Time& runTime,
            const fileName& dir,
            const label n
        ) = 0;

        //- Write the grains sel into <instance>/<local>/name_ (17 digits)
        virtual void writeFile
        (
            const Time& runTime,
            const word& instance,
            const fileName& local,
            const labelUList& sel
        ) const = 0;

        //- Replace the values by those of every processor, concatenated in
        //  processor order
        virtual void gatherAll() = 0;

        //- Write the values of the grains sel into a binary stream (raw
        //  bytes: the migration and halo of a decomposed cloud)
        virtual void packValues(Ostream& os, const labelUList& sel) const = 0;

        //- Append n values read from a binary stream written by
        //  packValues
        virtual void unpackValues(Istream& is, const label n) = 0;

        //- The fault of grain i ("" if none): not finite, not positive,
        //  an index outside [0, nIndex) (indexSource: what sets nIndex)
        virtual string fault
        (
            const label i,
            const label nIndex,
            const string& indexSource
        ) const = 0;
};


/*---------------------------------------------------------------------------*\
                         Class grainField Declaration
\*---------------------------------------------------------------------------*/

template<class Type>
class grainField
:
    public grainFieldBase,
    public DynamicList<Type>
{
public:

    //- The type in the files (label for bool)
    typedef typename std::conditional
    <
        std::is_same<Type, bool>::value, label, Type
    >::type fileType;


    // Constructors

        //- Construct empty and register with the storage
        grainField
        (
            grainStorage& storage,
            const word& name,
            const unsigned options = restart,
            const string& what = "a value"
        );


    // Member Functions

        //- The values of the grains sel in the file type
        List<fileType> fileValues(const labelUList& sel) const;

        using DynamicList<Type>::operator=;

        virtual label nGrains() const { return this->size(); }
        virtual void appendZero();
        virtual void compact(const labelUList& kept);
        virtual void reorder(const labelUList& order);
        virtual void appendFrom(const grainFieldBase& other);
        virtual void transferFrom(grainFieldBase& other);
        virtual void clearGrains() { this->clear(); }
        virtual void readFile
        (
            const Time& runTime,
            const fileName& dir,
            const label n
        );
        virtual void writeFile
        (
            const Time& runTime,
            const word& instance,
            const fileName& local,
            const labelUList& sel
        ) const;
        virtual void gatherAll();
        virtual void packValues(Ostream& os, const labelUList& sel) const;
        virtual void unpackValues(Istream& is, const label n);
        virtual string fault
        (
            const label i,
            const label nIndex,
            const string& indexSource
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
