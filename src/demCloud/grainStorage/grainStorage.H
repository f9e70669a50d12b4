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
    Foam::grainStorage

Group
    grpDemCloud

Description
    Structure-of-arrays storage of grains with one field registry: every
    grainField member of a derived class registers itself on construction
    (in declaration order), and the storage loops over its registered
    fields to append a grain, compact (removal), reorder (sort by id),
    append another storage's grains (the parts of a decomposed cloud),
    gather the processors' grains, read and write the restart fields
    (<time>/lagrangian/<cloud>/<field>, 17 digits) and check what was read
    (every file present and of the same length, no NaN or Inf, the
    positive and index fields in range). The first registered field is
    the key (demId of demGrains): its file defines the number of grains.

    A storage is not copyable (the registry holds the fields' addresses);
    transferGrains moves another storage's grains into this one.

    The list I/O of the cloud (writeList, readListFile, gatherAll) is here
    too, for the other per-cloud files (contact history, state).

SourceFiles
    grainStorage.C
    grainStorageTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef grainStorage_H
#define grainStorage_H

#include "grainField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class grainStorage Declaration
\*---------------------------------------------------------------------------*/

class grainStorage
{
    // Private Data

        //- The registered fields, in declaration order
        DynamicList<grainFieldBase*> fields_;


public:

    // Constructors

        //- Construct empty (the derived class's fields register)
        grainStorage() = default;

        //- No copy construct
        grainStorage(const grainStorage&) = delete;

        //- No copy assignment
        void operator=(const grainStorage&) = delete;


    //- Destructor
    virtual ~grainStorage() = default;


    // Member Functions

        // Registry

            //- Register a field (grainFieldBase's constructor)
            void registerField(grainFieldBase* field);

            //- The registered fields
            const UList<grainFieldBase*>& fields() const { return fields_; }

            //- The names of the registered fields
            wordList fieldNames() const;

            //- The names of the restart fields, each after a space
            string restartNames() const;

            //- Number of grains (of the key field)
            label nGrains() const
            {
                return fields_.size() ? fields_[0]->nGrains() : 0;
            }

            //- Grain i for the error messages ("grain i")
            virtual string grainName(const label i) const;


        // Edit

            //- Append one grain with every value zero; returns its index
            label appendZeroGrain();

            //- Keep the grains flagged true, in order; returns old-to-new
            //  (-1: removed)
            labelList compactGrains(const UList<bool>& keep);

            //- Reorder every field: new grain k = old grain order[k]
            void reorderGrains(const labelUList& order);

            //- Append the grains of another storage of the same class
            void appendGrains(const grainStorage& other);

            //- Move the grains of another storage of the same class into
            //  this one (other is left empty)
            void transferGrains(grainStorage& other);

            //- Remove every grain
            void clearGrains();


        // I/O

            //- Read the restart fields of the folder dir (the key first;
            //  FatalIOError naming the file if one is missing, cannot be
            //  parsed or has another length than the key)
            void readGrains(const Time& runTime, const fileName& dir);

            //- Write the restart fields of the grains sel into
            //  <instance>/<local>
            void writeGrains
            (
                const Time& runTime,
                const word& instance,
                const fileName& local,
                const labelUList& sel
            ) const;

            //- Replace the grains by those of every processor,
            //  concatenated in processor order
            void gatherGrains();

            //- Write the grains sel (every field, derived ones too) into a
            //  binary stream: their count, then each field's raw values
            void packGrains(Ostream& os, const labelUList& sel) const;

            //- Append the grains of a stream written by packGrains;
            //  returns their number
            label unpackGrains(Istream& is);

            //- FatalIOError naming dir/<field> and the grain on the first
            //  value no grain can have (see grainField); nIndex: the range
            //  of the index fields, indexSource: what sets it
            void checkGrains
            (
                const fileName& dir,
                const label nIndex,
                const string& indexSource
            ) const;


        // List I/O

            //- Write a list into <instance>/<local>/<name>, 17 digits
            //  (regIOobject::writeObject would move a field of another
            //  instance to the current time)
            template<class Type>
            static void writeList
            (
                const Time& runTime,
                const word& instance,
                const fileName& local,
                const word& name,
                const UList<Type>& values
            );

            //- Read an OpenFOAM list file (header, then the list): parse
            //  errors are FatalIOErrors of the stream, naming the file and
            //  the line
            template<class Type>
            static void readListFile
            (
                const Time& runTime,
                const fileName& file,
                List<Type>& values
            );

            //- All processors' lists, concatenated in processor order, on
            //  every processor
            template<class Type>
            static void gatherAll(List<Type>& values);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "grainField.C"
    #include "grainStorageTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
